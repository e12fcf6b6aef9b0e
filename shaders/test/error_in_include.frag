#version 410 core
// The error is in the included file, at its line 5.
out vec4 fragColour;
#include "test/inc/error_helper.glsl"

void main() { fragColour = helperColour(); }
