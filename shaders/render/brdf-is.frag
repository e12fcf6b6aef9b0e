// Mode brdf-is: directions from the BRDF's sampleBRDF (cosine-weighted by default).
#include "render/lib/accumulate.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  ibl_Dimensions dims = ibl_dimensions(2u, 0, ibl_uPassSamples);
  for (int i = 0; i < ibl_uCount; ++i) {
    vec2 u = ibl_sample2(dims, ibl_uFirst + i);
    float pdf = 0.0;
    vec3 L = sampleBRDF(u, s.V, s.N, s.X, s.Y, pdf);
    vec3 c = vec3(0.0);
    if (pdf > 0.0 && dot(s.N, L) > 0.0) c = ibl_finite(ibl_integrand(L, ibl_worldToMap(L), s) / pdf, acc);
    ibl_addUnit(acc, c, 1.0);
  }
  ibl_writeAccum(acc);
}
