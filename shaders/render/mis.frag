// Mode mis: environment and BRDF sampling combined (Veach 1997, ch. 9).
// Two-sample (default): each loop iteration draws one sample of each technique
// (n_env = n_brdf = N/2); a sample's value is 2 w_t f / p_t, and the pair is
// one unit. IBL_MIS_ONE_SAMPLE: each iteration picks a technique with
// probability 1/2 and its value is w_t f / (p_t / 2).
// Weights: balance w_t = p_t / (p_env + p_brdf); IBL_MIS_POWER: power (beta = 2),
// w_t = p_t^2 / (p_env^2 + p_brdf^2), written as 1 / (1 + (p_o / p_t)^2).
#ifndef IBL_BRDF_HAS_PDF
#error "the mis mode needs pdfBRDF"
#endif
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"

float ibl_misWeight(float pdfThis, float pdfOther) {
#ifdef IBL_MIS_POWER
  float q = pdfOther / pdfThis;
  return 1.0 / (1.0 + q * q);
#else
  return pdfThis / (pdfThis + pdfOther);
#endif
}

// Value 2 w f / p of an environment sample (0 when it cannot contribute).
vec3 ibl_envTechnique(uvec4 key, ibl_Shading s, inout ibl_Accum acc) {
  ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), ibl_unit2(ibl_randomBlock(key, 1u)));
  vec3 L = ibl_uEnvToWorld * e.direction;
  if (!(e.pdf > 0.0) || dot(s.N, L) <= 0.0) return vec3(0.0);
  float pb = pdfBRDF(L, s.V, s.N, s.X, s.Y);
  return ibl_finite(ibl_integrand(L, e.direction, s) * (2.0 * ibl_misWeight(e.pdf, pb) / e.pdf), acc);
}

vec3 ibl_brdfTechnique(uvec4 key, ibl_Shading s, inout ibl_Accum acc) {
  float pb = 0.0;
  vec3 L = sampleBRDF(ibl_unit2(ibl_randomBlock(key, 2u)), s.V, s.N, s.X, s.Y, pb);
  if (!(pb > 0.0) || dot(s.N, L) <= 0.0) return vec3(0.0);
  vec3 m = ibl_worldToMap(L);
  float pe = ibl_pdfEnv(m);
  return ibl_finite(ibl_integrand(L, m, s) * (2.0 * ibl_misWeight(pb, pe) / pb), acc);
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 key = ibl_key(uint(ibl_uFirst + i));
#ifdef IBL_MIS_ONE_SAMPLE
    bool env = ibl_unitFloat(ibl_randomBlock(key, 3u).x) < 0.5;
    ibl_addUnit(acc, env ? ibl_envTechnique(key, s, acc) : ibl_brdfTechnique(key, s, acc), 1.0);
#else
    vec3 ce = ibl_envTechnique(key, s, acc);
    vec3 cb = ibl_brdfTechnique(key, s, acc);
    ibl_addUnit(acc, 0.5 * (ce + cb), 2.0);
#endif
  }
  ibl_writeAccum(acc);
}
