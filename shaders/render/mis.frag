// Mode mis: environment and BRDF sampling combined (Veach 1997, ch. 9; docs/mis.md).
// Two-sample (default), Veach's multi-sample MIS: of a pass's N samples, n_env come
// from the environment and n_brdf = N - n_env from the BRDF: samples [0, n_env) are
// environment samples, [n_env, N) BRDF samples, each technique in its own loop (llvmpipe
// runs both sides of a branch; a loop it leaves). n_env is ibl_uEnvSamples (a fixed
// fraction, or the image probe's) or, with IBL_MIS_PER_PIXEL, this pixel's own count from
// the per-pixel probe (ibl_uMisEnvCounts). With c_t = n_t / N, a sample's value is
// w_t f / (c_t p_t) and the pixel is the mean over all N values.
// IBL_MIS_ONE_SAMPLE: each iteration picks the environment with probability
// c_env = F (the BRDF with c_brdf = 1 - F) and its value is w_t f / (c_t p_t).
// Weights: balance w_t = c_t p_t / (c_env p_env + c_brdf p_brdf); IBL_MIS_POWER:
// power (beta = 2), w_t = (c_t p_t)^2 / sum (c_k p_k)^2, written as 1 / (1 + q^2),
// q = c_o p_o / (c_t p_t). IBL_MIS_OPTIMAL: Kondapaneni et al. 2019's optimal weights in
// their direct form, v = a_env + a_brdf + (f - a_env p_env - a_brdf p_brdf) / q with
// q = c_env p_env + c_brdf p_brdf and this pixel's a_t from an independent probe
// (ibl_uMisAlphaEnv, ibl_uMisAlphaBrdf): unbiased for any a, as each p_t integrates to 1
// (a BRDF sample the sampler fails to draw counts as a point of f = p_env = 0).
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
#include "render/lib/mis_sample.glsl"

uniform float ibl_uEnvShare;   // c_env: n_env / N, one-sample: the probability of an environment sample
uniform float ibl_uBrdfShare;  // c_brdf = 1 - c_env
#ifndef IBL_MIS_ONE_SAMPLE
uniform int ibl_uEnvSamples;  // n_env: samples [0, n_env) of a pass are environment samples
layout(location = 2) out vec4 ibl_outEnvSum;      // (sum of env sample values rgb, env samples)
layout(location = 3) out vec4 ibl_outBrdfSquares;  // (sum of squared shifted BRDF sample values rgb, 0)
#endif
// The probes' textures are at their resolution: texel (x, y) / ibl_uMisProbeScale holds this pixel's.
#ifdef IBL_MIS_PER_PIXEL
uniform sampler2D ibl_uMisEnvCounts;  // r: this pixel's n_env (an integer in [0, N])
#endif
#ifdef IBL_MIS_OPTIMAL
uniform sampler2D ibl_uMisAlphaEnv;   // rgb: this pixel's a_env
uniform sampler2D ibl_uMisAlphaBrdf;  // rgb: this pixel's a_brdf
#endif
#if defined(IBL_MIS_PER_PIXEL) || defined(IBL_MIS_OPTIMAL)
uniform int ibl_uMisProbeScale;
#endif

// This pixel's allocation: n_env, c_env, c_brdf (and the optimal weights' a_t).
int ibl_nEnv;
float ibl_cEnv;
float ibl_cBrdf;
vec3 ibl_alphaEnv = vec3(0.0);
vec3 ibl_alphaBrdf = vec3(0.0);

void ibl_misAllocation() {
  ibl_cEnv = ibl_uEnvShare;
  ibl_cBrdf = ibl_uBrdfShare;
#ifndef IBL_MIS_ONE_SAMPLE
  ibl_nEnv = ibl_uEnvSamples;
#endif
#if defined(IBL_MIS_PER_PIXEL) || defined(IBL_MIS_OPTIMAL)
  ivec2 pixel = ivec2(ibl_fragPixel()) / ibl_uMisProbeScale;
#endif
#ifdef IBL_MIS_PER_PIXEL
  ibl_nEnv = int(texelFetch(ibl_uMisEnvCounts, pixel, 0).r);
  ibl_cEnv = float(ibl_nEnv) / float(ibl_uPassSamples);
  ibl_cBrdf = float(ibl_uPassSamples - ibl_nEnv) / float(ibl_uPassSamples);
#endif
#ifdef IBL_MIS_OPTIMAL
  ibl_alphaEnv = texelFetch(ibl_uMisAlphaEnv, pixel, 0).rgb;
  ibl_alphaBrdf = texelFetch(ibl_uMisAlphaBrdf, pixel, 0).rgb;
#endif
}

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

#ifdef IBL_MIS_OPTIMAL
// The direct estimator's value of a sample of either technique.
vec3 ibl_optimalValue(ibl_MisSample m, inout ibl_Accum acc) {
  vec3 alphas = ibl_alphaEnv + ibl_alphaBrdf;
  if (!m.drawn) return ibl_finite(alphas - ibl_alphaBrdf / ibl_cBrdf, acc);
  float q = ibl_cEnv * m.pEnv + ibl_cBrdf * m.pBrdf;
  return ibl_finite(alphas + (ibl_misIntegrand(m) - ibl_alphaEnv * m.pEnv - ibl_alphaBrdf * m.pBrdf) / q, acc);
}
#endif

// Value w f / (c p) of an environment sample (0 when it cannot contribute): entry e of
// the draw's sample list, which holds its world direction, pdfEnv and radiance.
vec3 ibl_envTechnique(ibl_EnvListEntry e, ibl_Shading s, inout ibl_Accum acc) {
#ifdef IBL_MIS_OPTIMAL
  return ibl_optimalValue(ibl_misEnvSample(e, s, ibl_cBrdf > 0.0, true), acc);
#else
  ibl_MisSample m = ibl_misEnvSample(e, s, ibl_cBrdf > 0.0, false);
  if (m.cosine <= 0.0 || !(m.pEnv > 0.0)) return vec3(0.0);
  float cpb = ibl_cBrdf > 0.0 ? ibl_cBrdf * m.pBrdf : 0.0;
  return ibl_finite(m.fL * (m.cosine * ibl_misFactor(ibl_cEnv * m.pEnv, cpb)), acc);
#endif
}

// Value of a BRDF sample; its pdfEnv from the radiance cube's alpha (the texel's probability).
vec3 ibl_brdfTechnique(vec2 u, ibl_Shading s, inout ibl_Accum acc) {
#ifdef IBL_MIS_OPTIMAL
  return ibl_optimalValue(ibl_misBrdfSample(u, s, ibl_cEnv > 0.0), acc);
#else
  ibl_MisSample m = ibl_misBrdfSample(u, s, false);
  if (!m.drawn || m.cosine <= 0.0) return vec3(0.0);
  return ibl_finite(m.fL * (m.cosine * ibl_misFactor(ibl_cBrdf * m.pBrdf, ibl_cEnv * m.pEnv)), acc);
#endif
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_misAllocation();
  ibl_Accum acc = ibl_accumStart();
#ifdef IBL_MIS_ONE_SAMPLE
  // Every technique's dimensions for every sample s of the pass (sequence index pass N + s).
  ibl_Dimensions envDims = ibl_dimensions(1u, 0, ibl_uPassSamples);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, 0, ibl_uPassSamples);
  ibl_Dimensions choiceDims = ibl_dimensions(3u, 0, ibl_uPassSamples);
  ibl_EnvListCursor list = ibl_envListCursor(envDims);
  // Iteration i may take list entry i: at most one per iteration, so distinct within the draw.
  for (int i = 0; i < ibl_uCount; ++i) {
    int si = ibl_uFirst + i;
    bool env = ibl_sample2(choiceDims, si).x < ibl_cEnv;
    ibl_addUnit(acc,
                env ? ibl_envTechnique(ibl_envListEntry(list, si), s, acc)
                    : ibl_brdfTechnique(ibl_sample2(brdfDims, si), s, acc),
                1.0);
  }
  ibl_writeAccum(acc);
#else
  // This draw's samples [ibl_uFirst, end): first the environment ones, then the BRDF ones.
  // Each technique's own sequence: environment samples [0, n_env), BRDF samples [n_env, N).
  ibl_Dimensions envDims = ibl_dimensions(1u, 0, ibl_nEnv);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, ibl_nEnv, ibl_uPassSamples - ibl_nEnv);
  ibl_EnvListCursor list = ibl_envListCursor(envDims);
  int end = ibl_uFirst + ibl_uCount;
  vec4 envSum = vec4(0.0);
  for (int i = ibl_uFirst; i < min(end, ibl_nEnv); ++i) {
    vec3 ce = ibl_envTechnique(ibl_envListEntry(list, i), s, acc);
    ibl_addUnit(acc, ce, 1.0);  // acc.sumSquares: the environment samples' squares
    envSum += vec4(ce, 1.0);
  }
  vec3 brdfSquares = vec3(0.0), brdfShift = ibl_shiftOf(ibl_uShiftBrdf);
  for (int i = max(ibl_uFirst, ibl_nEnv); i < end; ++i) {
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
