#version 410 core
// Test pass for drawSplit: iterations [uFirst, uFirst + uCount) add
// (1, i >> 12, i & 63) and each draw adds 1 to alpha, so a dropped, repeated
// or shifted range changes an exactly known sum (all sums stay below 2^24).
uniform int uFirst;
uniform int uCount;
out vec4 fragColour;

void main() {
  vec3 sum = vec3(0.0);
  for (int k = 0; k < uCount; ++k) {
    int i = uFirst + k;
    sum += vec3(1.0, float(i >> 12), float(i & 63));
  }
  fragColour = vec4(sum, 1.0);
}
