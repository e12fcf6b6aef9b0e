#version 410 core
// Writes the fragment's window coordinates, to pin down readback orientation.
out vec4 fragColour;

void main() { fragColour = vec4(gl_FragCoord.xy, 0.0, 1.0); }
