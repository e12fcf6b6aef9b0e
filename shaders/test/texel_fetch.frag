#version 410 core
// Copies a 2D texture texel for texel into a target of the same size.
uniform sampler2D uImage;
out vec4 fragColour;

void main() { fragColour = texelFetch(uImage, ivec2(gl_FragCoord.xy), 0); }
