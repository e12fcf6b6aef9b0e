#version 410 core
// cycle_a includes cycle_b, which includes cycle_a again.
#include "test/inc/cycle_a.glsl"
out vec4 fragColour;
void main() { fragColour = vec4(1.0); }
