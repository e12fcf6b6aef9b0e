#version 410 core
// Compiles, but declares a function that nothing defines: the link fails.
vec4 neverDefined();
out vec4 fragColour;
void main() { fragColour = neverDefined(); }
