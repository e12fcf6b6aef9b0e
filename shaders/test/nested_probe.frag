#version 410 core
// tests/unit/gl_lane_probe_test: what loops shaped like the convolution's cost llvmpipe's loop
// counter. An outer loop of uOuter iterations (odd ones continue at once when uSkip is 1); in
// its body a loop of uMiddle iterations, each running an inner loop of uInner; then, inside
// if (uGuard != 0), a loop of uGuarded; after it all uSecond iterations of a last loop, which
// runs what the counter has left.
uniform int uOuter;
uniform int uMiddle;
uniform int uInner;
uniform int uGuard;
uniform int uGuarded;
uniform int uSkip;
uniform int uSecond;
out vec4 fragColour;

void main() {
  int a = 0;
  for (int v = 0; v < uOuter; ++v) {
    if (uSkip != 0 && (v & 1) == 1) continue;
    for (int m = 0; m < uMiddle; ++m)
      for (int u = 0; u < uInner; ++u) {
        if ((u & 1) == 1) continue;
        ++a;
      }
    if (uGuard != 0) {
      for (int g = 0; g < uGuarded; ++g) ++a;
    }
  }
  int b = 0;
  for (int i = 0; i < uSecond; ++i) ++b;
  fragColour = vec4(float(a), float(b), 0.0, 1.0);
}
