// Mode mis: environment and BRDF sampling combined (Veach 1997, ch. 9).
// Two-sample (default), Veach's multi-sample MIS: of a pass's N samples, n_env =
// ceil(F N) come from the environment and n_brdf = N - n_env from the BRDF
// (F = --mis-env-fraction, 1/2 by default): samples [0, n_env) are environment
// samples, [n_env, N) BRDF samples, each technique in its own loop (llvmpipe
// runs both sides of a branch; a loop it leaves). With c_t = n_t / N, a sample's
// value is w_t f / (c_t p_t) and the pixel is the mean over all N values.
// IBL_MIS_ONE_SAMPLE: each iteration picks the environment with probability
// c_env = F (the BRDF with c_brdf = 1 - F) and its value is w_t f / (c_t p_t).
// Weights: balance w_t = c_t p_t / (c_env p_env + c_brdf p_brdf); IBL_MIS_POWER:
// power (beta = 2), w_t = (c_t p_t)^2 / sum (c_k p_k)^2, written as 1 / (1 + q^2),
// q = c_o p_o / (c_t p_t).
// Environment samples are entries of the draw's sample list (render/lib/env_list.glsl):
// the k-th environment sample of a pixel in a draw is entry (o + k) mod M.
// Two-sample accumulates each technique's moments apart (locations 2 and 3), as
// the two kinds of samples are independent but not identically distributed:
// the variance of the mean is sum_t n_t Var(v_t) / N^2 (render/accumulation.cpp).
#ifndef IBL_BRDF_HAS_PDF
#error "the mis mode needs pdfBRDF"
#endif
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
#include "render/lib/env_list.glsl"

uniform float ibl_uEnvShare;   // c_env: n_env / N, one-sample: the probability of an environment sample
uniform float ibl_uBrdfShare;  // c_brdf = 1 - c_env
#ifndef IBL_MIS_ONE_SAMPLE
uniform int ibl_uEnvSamples;  // n_env: samples [0, n_env) of a pass are environment samples
layout(location = 2) out vec4 ibl_outEnvSum;      // (sum of env sample values rgb, env samples)
layout(location = 3) out vec4 ibl_outBrdfSquares;  // (sum of squared shifted BRDF sample values rgb, 0)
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

// Value w f / (c p) of an environment sample (0 when it cannot contribute): entry e of
// the draw's sample list, which holds its world direction, pdfEnv and radiance.
vec3 ibl_envTechnique(ibl_EnvListEntry e, ibl_Shading s, inout ibl_Accum acc) {
  float cosine = dot(s.N, e.L);
  if (cosine <= 0.0 || !(e.pdf > 0.0)) return vec3(0.0);
  float cpb = ibl_uBrdfShare > 0.0 ? ibl_uBrdfShare * pdfBRDF(e.L, s.V, s.N, s.X, s.Y) : 0.0;
  return ibl_finite(BRDF(e.L, s.V, s.N, s.X, s.Y) * e.radiance * (cosine * ibl_misFactor(ibl_uEnvShare * e.pdf, cpb)),
                    acc);
}

// Value of a BRDF sample; its pdfEnv from the radiance cube's alpha (the texel's probability).
vec3 ibl_brdfTechnique(vec2 u, ibl_Shading s, inout ibl_Accum acc) {
  float pb = 0.0;
  vec3 L = sampleBRDF(u, s.V, s.N, s.X, s.Y, pb);
  float cosine = dot(s.N, L);
  if (!(pb > 0.0) || cosine <= 0.0) return vec3(0.0);
  vec3 m = ibl_worldToMap(L);
  vec4 t = textureLod(ibl_uEnvCube, m, 0.0);
  float cpe = ibl_uEnvShare * ibl_pdfEnvOfTexel(t.a, m);
  return ibl_finite(BRDF(L, s.V, s.N, s.X, s.Y) * t.rgb * (cosine * ibl_misFactor(ibl_uBrdfShare * pb, cpe)), acc);
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
#ifdef IBL_MIS_ONE_SAMPLE
  // Every technique's dimensions for every sample s of the pass (sequence index pass N + s).
  ibl_Dimensions envDims = ibl_dimensions(1u, 0, ibl_uPassSamples);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, 0, ibl_uPassSamples);
  ibl_Dimensions choiceDims = ibl_dimensions(3u, 0, ibl_uPassSamples);
  uint o = ibl_envListOffset(envDims);
  // Iteration i may take list entry i: at most one per iteration, so distinct within the draw.
  for (int i = 0; i < ibl_uCount; ++i) {
    int si = ibl_uFirst + i;
    bool env = ibl_sample2(choiceDims, si).x < ibl_uEnvShare;
    ibl_addUnit(acc,
                env ? ibl_envTechnique(ibl_envListEntry(o, envDims, si), s, acc)
                    : ibl_brdfTechnique(ibl_sample2(brdfDims, si), s, acc),
                1.0);
  }
  ibl_writeAccum(acc);
#else
  // This draw's samples [ibl_uFirst, end): first the environment ones, then the BRDF ones.
  // Each technique's own sequence: environment samples [0, n_env), BRDF samples [n_env, N).
  ibl_Dimensions envDims = ibl_dimensions(1u, 0, ibl_uEnvSamples);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, ibl_uEnvSamples, ibl_uPassSamples - ibl_uEnvSamples);
  uint o = ibl_envListOffset(envDims);
  int end = ibl_uFirst + ibl_uCount;
  vec4 envSum = vec4(0.0);
  for (int i = ibl_uFirst; i < min(end, ibl_uEnvSamples); ++i) {
    vec3 ce = ibl_envTechnique(ibl_envListEntry(o, envDims, i), s, acc);
    ibl_addUnit(acc, ce, 1.0);  // acc.sumSquares: the environment samples' squares
    envSum += vec4(ce, 1.0);
  }
  vec3 brdfSquares = vec3(0.0), brdfShift = ibl_shiftOf(ibl_uShiftBrdf);
  for (int i = max(ibl_uFirst, ibl_uEnvSamples); i < end; ++i) {
    vec3 cb = ibl_brdfTechnique(ibl_sample2(brdfDims, i), s, acc);
    acc.sum += cb;
    acc.samples += 1.0;
    brdfSquares += (cb - brdfShift) * (cb - brdfShift);
  }
  ibl_writeAccum(acc);
  ibl_outEnvSum = envSum;
  ibl_outBrdfSquares = vec4(brdfSquares, 0.0);
#endif
}
