#version 410 core
// Which pixels share llvmpipe's loop counter, and how it counts (tests/unit/gl_lane_probe_test).
// Pixels uHeavy and uHeavy2 run uFirst and uFirst2 iterations of a first loop, every other
// pixel none; then every pixel runs uSecond. A pixel whose second loop comes out short shares
// its counter with a heavy pixel. Writes (first, second, x, y).
uniform ivec2 uHeavy;
uniform ivec2 uHeavy2;
uniform int uFirst;
uniform int uFirst2;
uniform int uSecond;
out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int n1 = p == uHeavy ? uFirst : (p == uHeavy2 ? uFirst2 : 0);
  int a = 0;
  for (int i = 0; i < n1; ++i) ++a;
  int b = 0;
  for (int i = 0; i < uSecond; ++i) ++b;
  fragColour = vec4(float(a), float(b), float(p.x), float(p.y));
}
