// Mode uniform: directions uniform over the hemisphere around N, pdf 1 / (2 pi).
#include "render/lib/accumulate.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  ibl_Dimensions dims = ibl_dimensions(0u, 0, ibl_uPassSamples);
  for (int i = 0; i < ibl_uCount; ++i) {
    vec2 u = ibl_sample2(dims, ibl_uFirst + i);
    float z = u.x;
    float r = sqrt(max(0.0, 1.0 - z * z));
    float phi = 2.0 * ibl_PI * u.y;
    vec3 L = r * cos(phi) * s.X + r * sin(phi) * s.Y + z * s.N;
    vec3 c = ibl_finite(ibl_integrand(L, ibl_worldToMap(L), s) * (2.0 * ibl_PI), acc);
    ibl_addUnit(acc, c, 1.0);
  }
  ibl_writeAccum(acc);
}
