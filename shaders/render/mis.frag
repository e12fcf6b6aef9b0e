// Mode mis: environment and BRDF sampling combined (Veach 1997, ch. 9).
// Two-sample (default), Veach's multi-sample MIS: of a pass's N samples, n_env =
// ceil(N/2) come from the environment and n_brdf = floor(N/2) from the BRDF
// (loop iteration i draws an environment sample, and a BRDF sample while
// i < ibl_uBrdfIterations). With c_t = n_t / N, a sample's value is
// w_t f / (c_t p_t) and the pixel is the mean over all N values.
// IBL_MIS_ONE_SAMPLE: each iteration picks a technique with probability 1/2
// (c_t = 1/2) and its value is w_t f / (p_t / 2).
// Weights: balance w_t = c_t p_t / (c_env p_env + c_brdf p_brdf); IBL_MIS_POWER:
// power (beta = 2), w_t = (c_t p_t)^2 / sum (c_k p_k)^2, written as 1 / (1 + q^2),
// q = c_o p_o / (c_t p_t).
// Two-sample accumulates each technique's moments apart (locations 2 and 3), as
// the two kinds of samples are independent but not identically distributed:
// the variance of the mean is sum_t n_t Var(v_t) / N^2 (render/accumulation.cpp).
#ifndef IBL_BRDF_HAS_PDF
#error "the mis mode needs pdfBRDF"
#endif
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"

#ifdef IBL_MIS_ONE_SAMPLE
const float ibl_uEnvShare = 0.5;  // one-sample: each technique with probability 1/2
const float ibl_uBrdfShare = 0.5;
#else
uniform int ibl_uBrdfIterations;  // floor(N/2): iterations that also draw a BRDF sample
uniform float ibl_uEnvShare;      // c_env = n_env / N
uniform float ibl_uBrdfShare;     // c_brdf = n_brdf / N
layout(location = 2) out vec4 ibl_outEnvSum;      // (sum of env sample values rgb, env samples)
layout(location = 3) out vec4 ibl_outBrdfSquares;  // (sum of squared BRDF sample values rgb, 0)
#endif

// 1 / (c_t p_t) times the weight of technique t (c_t p_t > 0); 0 when the other cannot produce it.
float ibl_misFactor(float cpThis, float cpOther) {
  if (!(cpOther > 0.0)) return 1.0 / cpThis;
#ifdef IBL_MIS_POWER
  float q = cpOther / cpThis;
  return 1.0 / (cpThis * (1.0 + q * q));
#else
  return 1.0 / (cpThis + cpOther);
#endif
}

// Value w f / (c p) of an environment sample (0 when it cannot contribute).
vec3 ibl_envTechnique(uvec4 key, ibl_Shading s, inout ibl_Accum acc) {
  ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), ibl_unit2(ibl_randomBlock(key, 1u)));
  vec3 L = ibl_uEnvToWorld * e.direction;
  if (!(e.pdf > 0.0) || dot(s.N, L) <= 0.0) return vec3(0.0);
  float cpb = ibl_uBrdfShare > 0.0 ? ibl_uBrdfShare * pdfBRDF(L, s.V, s.N, s.X, s.Y) : 0.0;
  return ibl_finite(ibl_integrand(L, e.direction, s) * ibl_misFactor(ibl_uEnvShare * e.pdf, cpb), acc);
}

vec3 ibl_brdfTechnique(uvec4 key, ibl_Shading s, inout ibl_Accum acc) {
  float pb = 0.0;
  vec3 L = sampleBRDF(ibl_unit2(ibl_randomBlock(key, 2u)), s.V, s.N, s.X, s.Y, pb);
  if (!(pb > 0.0) || dot(s.N, L) <= 0.0) return vec3(0.0);
  vec3 m = ibl_worldToMap(L);
  float pe = ibl_pdfEnv(m);
  return ibl_finite(ibl_integrand(L, m, s) * ibl_misFactor(ibl_uBrdfShare * pb, ibl_uEnvShare * pe), acc);
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
#ifndef IBL_MIS_ONE_SAMPLE
  vec4 envSum = vec4(0.0);
  vec3 brdfSquares = vec3(0.0);
#endif
  for (int i = 0; i < ibl_uCount; ++i) {
    int iteration = ibl_uFirst + i;
    uvec4 key = ibl_key(uint(iteration));
#ifdef IBL_MIS_ONE_SAMPLE
    bool env = ibl_unitFloat(ibl_randomBlock(key, 3u).x) < 0.5;
    ibl_addUnit(acc, env ? ibl_envTechnique(key, s, acc) : ibl_brdfTechnique(key, s, acc), 1.0);
#else
    vec3 ce = ibl_envTechnique(key, s, acc);
    ibl_addUnit(acc, ce, 1.0);  // acc.sumSquares: the env samples' squares
    envSum += vec4(ce, 1.0);
    if (iteration < ibl_uBrdfIterations) {
      vec3 cb = ibl_brdfTechnique(key, s, acc);
      acc.sum += cb;
      acc.samples += 1.0;
      brdfSquares += cb * cb;
    }
#endif
  }
  ibl_writeAccum(acc);
#ifndef IBL_MIS_ONE_SAMPLE
  ibl_outEnvSum = envSum;
  ibl_outBrdfSquares = vec4(brdfSquares, 0.0);
#endif
}
