#version 410 core
// Line 3 includes a file that does not exist.
#include "test/inc/does_not_exist.glsl"
out vec4 fragColour;
void main() { fragColour = vec4(1.0); }
