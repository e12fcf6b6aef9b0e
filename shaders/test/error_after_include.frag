#version 410 core
// The included file is fine; the error is in this file at line 9, after it,
// so line numbers must resume correctly behind an include.
out vec4 fragColour;
#include "test/inc/good_helper.glsl"
#include "test/inc/good_helper.glsl"

void main() {
  fragColour = goodColour() + alsoUndeclared;
}
