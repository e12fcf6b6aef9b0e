// Included by test/error_in_include.frag; line 5 uses an undeclared name.

vec4 helperColour() {
  float a = 1.0;
  return vec4(a, undeclaredThing, 0.0, 1.0);
}
