// Mode directional: one directional light (BRDF Explorer's view without IBL),
// no environment and no randomness: L_o = f_r(L, V) E max(N.L, 0), one sample per pass.
#include "render/lib/accumulate.glsl"
uniform vec3 ibl_uLightDirection;  // unit, toward the light, world frame
uniform vec3 ibl_uLightIrradiance;
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  for (int i = ibl_uFirst; i < ibl_uFirst + ibl_uCount; ++i) {
    vec3 L = ibl_uLightDirection;
    vec3 c = BRDF(L, s.V, s.N, s.X, s.Y) * ibl_uLightIrradiance * max(dot(s.N, L), 0.0);
    ibl_addUnit(acc, ibl_finite(c, acc), 1.0);
  }
  ibl_writeAccum(acc);
}
