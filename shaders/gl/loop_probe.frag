#version 410 core
// Counts the iterations two loops really run (ibl::gl::probeLoopLimit).
// llvmpipe ends loops early without an error; the second loop tells whether
// the limit is per loop or shared by the whole invocation.
uniform int uIterations;
out vec4 fragColour;

void main() {
  int first = 0;
  for (int i = 0; i < uIterations; ++i) ++first;
  int second = 0;
  for (int i = 0; i < uIterations; ++i) ++second;
  fragColour = vec4(float(first), float(second), 0.0, 1.0);
}
