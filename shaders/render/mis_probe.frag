// mis's probes (libcommon/render/montecarlo/mis_probe.cpp, docs/mis.md): short two-sample
// renders whose per-pixel sums the CPU turns into the render's per-pixel allocation
// (IBL_MIS_PROBE_ALLOCATION) or the optimal weights' a_t (IBL_MIS_PROBE_CONTROL).
// Allocation: n_env = N / 2, so the probe's density is q0 = (p_env + p_brdf) / 2 (c0 = 1/2), and
// for each candidate share c_j of the render the second moment of its one-sample estimator,
// M(c_j) = E_q0[y^2 / (q_j q0)], q_j = c_j p_env + (1 - c_j) p_brdf, y = mean(f_r L cos) over
// RGB, is summed (+Inf where q_j = 0 and y > 0: c_j cannot reach that sample). For two-sample's
// variance, which needs each pixel's squared means, the environment technique's mean at c_j,
// E_q0[y p_env / (q_j q0)] (j = 1..9), and the pixel's mean E_q0[y / q0] are summed over two
// independent halves of the samples (even and odd indices: each half has as many draws of each
// technique), so that the product of the halves' means is an unbiased square.
//   0: M(c_0..c_3)  1: M(c_4..c_7)  2: (M(c_8..c_10), samples)
//   3: E0(c_1..c_4)  4: E0(c_5..c_8)  5: E1(c_1..c_4)  6: E1(c_5..c_8)  7: (E0(c_9), E1(c_9), I0, I1)
// Control: the render's c_env at this pixel (ibl_uMisEnvShares) gives its density q_r; the probe
// draws n_env = round(c N) of its N (at least one of a technique the render uses), density q_p,
// and sums the terms of A_ik = E[p_i p_k / (q_r q_p)] and b_i = E[f p_i / (q_r q_p)].
//   0: (A_ee, A_eb, A_bb, samples)  1: (b_env rgb, 0)  2: (b_brdf rgb, 0)
// Alone (brdf-compile's check of every render shader): the allocation probe.
#if !defined(IBL_MIS_PROBE_ALLOCATION) && !defined(IBL_MIS_PROBE_CONTROL)
#define IBL_MIS_PROBE_ALLOCATION 1
#endif
#ifndef IBL_BRDF_HAS_PDF
#error "the mis mode needs pdfBRDF"
#endif
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
#include "render/lib/env_list.glsl"
#include "render/lib/mis_sample.glsl"

// Environment sample i of this probe pixel: a draw of its own from envcdf's table (blocks 4 and 5
// of the sample's key), as a list entry holds it. A probe takes a few samples a pixel, fewer than
// a list pass would draw (libcommon/render/montecarlo/mis_probe.cpp).
ibl_EnvListEntry ibl_probeEnvEntry(int i) {
  vec4 drawn;
  vec3 d = ibl_drawEnvSample(ibl_uEnvCube, ibl_key(uint(i)), 4u, drawn);
  ibl_EnvListEntry e;
  e.L = ibl_uEnvToWorld * d;
  e.pdf = drawn.a;
  e.radiance = drawn.rgb;
  return e;
}

layout(location = 2) out vec4 ibl_outProbe2;
layout(location = 3) out vec4 ibl_outProbe3;
#ifdef IBL_MIS_PROBE_ALLOCATION
layout(location = 4) out vec4 ibl_outProbe4;
layout(location = 5) out vec4 ibl_outProbe5;
layout(location = 6) out vec4 ibl_outProbe6;
layout(location = 7) out vec4 ibl_outProbe7;
#endif

#ifdef IBL_MIS_PROBE_ALLOCATION
// libcommon/render/montecarlo/mis_pixel_allocation.hpp's kMisShareCandidates, in order.
const float ibl_kShares[11] = float[11](0.0, 0.0625, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 0.9375, 1.0);
float ibl_moments[11];
float ibl_envMeans[18];  // half h, candidate c_j (j = 1..9) at 9 h + j - 1
float ibl_sums[2];
float ibl_samples = 0.0;

void ibl_probeAdd(ibl_MisSample x, float c0, int part) {
  ibl_samples += 1.0;
  vec3 f = ibl_misIntegrand(x);
  float y = (f.r + f.g + f.b) / 3.0;
  if (!(y > 0.0) || isinf(y)) return;
  float q0 = c0 * x.pEnv + (1.0 - c0) * x.pBrdf;
  float g = y / q0;
  ibl_sums[part] += g;
  for (int j = 0; j < 11; ++j) {
    float q = ibl_kShares[j] * x.pEnv + (1.0 - ibl_kShares[j]) * x.pBrdf;
    ibl_moments[j] += q > 0.0 ? g * (y / q) : uintBitsToFloat(0x7f800000u);
    if (j > 0 && j < 10 && q > 0.0) ibl_envMeans[9 * part + j - 1] += g * (x.pEnv / q);
  }
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  for (int j = 0; j < 11; ++j) ibl_moments[j] = 0.0;
  ibl_sums[0] = ibl_sums[1] = 0.0;
  for (int j = 0; j < 18; ++j) ibl_envMeans[j] = 0.0;
  int nEnv = ibl_uPassSamples / 2;
  float c0 = float(nEnv) / float(ibl_uPassSamples);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, nEnv, ibl_uPassSamples - nEnv);
  int end = ibl_uFirst + ibl_uCount;
  for (int i = ibl_uFirst; i < min(end, nEnv); ++i)
    ibl_probeAdd(ibl_misEnvSample(ibl_probeEnvEntry(i), s, true, false), c0, i & 1);
  for (int i = max(ibl_uFirst, nEnv); i < end; ++i)
    ibl_probeAdd(ibl_misBrdfSample(ibl_sample2(brdfDims, i), s, false), c0, i & 1);
  ibl_outSum = vec4(ibl_moments[0], ibl_moments[1], ibl_moments[2], ibl_moments[3]);
  ibl_outMoments = vec4(ibl_moments[4], ibl_moments[5], ibl_moments[6], ibl_moments[7]);
  ibl_outProbe2 = vec4(ibl_moments[8], ibl_moments[9], ibl_moments[10], ibl_samples);
  ibl_outProbe3 = vec4(ibl_envMeans[0], ibl_envMeans[1], ibl_envMeans[2], ibl_envMeans[3]);
  ibl_outProbe4 = vec4(ibl_envMeans[4], ibl_envMeans[5], ibl_envMeans[6], ibl_envMeans[7]);
  ibl_outProbe5 = vec4(ibl_envMeans[9], ibl_envMeans[10], ibl_envMeans[11], ibl_envMeans[12]);
  ibl_outProbe6 = vec4(ibl_envMeans[13], ibl_envMeans[14], ibl_envMeans[15], ibl_envMeans[16]);
  ibl_outProbe7 = vec4(ibl_envMeans[8], ibl_envMeans[17], ibl_sums[0], ibl_sums[1]);
}
#endif

#ifdef IBL_MIS_PROBE_CONTROL
uniform sampler2D ibl_uMisEnvShares;  // r: the render's c_env at this pixel
vec4 ibl_a = vec4(0.0);               // (A_ee, A_eb, A_bb, samples)
vec3 ibl_bEnv = vec3(0.0);
vec3 ibl_bBrdf = vec3(0.0);

void ibl_probeAdd(ibl_MisSample x, float cRender, float cProbe) {
  ibl_a.w += 1.0;
  if (!x.drawn) {
    // The point the failed BRDF draws stand for: p_env = f = 0, p_brdf / q = 1 / c_brdf.
    ibl_a.z += 1.0 / ((1.0 - cRender) * (1.0 - cProbe));
    return;
  }
  float w = 1.0 / ((cRender * x.pEnv + (1.0 - cRender) * x.pBrdf) * (cProbe * x.pEnv + (1.0 - cProbe) * x.pBrdf));
  vec3 f = ibl_misIntegrand(x);
  vec3 a = vec3(x.pEnv * x.pEnv, x.pEnv * x.pBrdf, x.pBrdf * x.pBrdf) * w;
  vec3 bEnv = f * (x.pEnv * w);
  vec3 bBrdf = f * (x.pBrdf * w);
  // A non-finite term (a pdf that overflowed) is left out: a_t is a guess; the render stays unbiased.
  if (any(isinf(a)) || any(isnan(a)) || any(isinf(bEnv)) || any(isnan(bEnv)) || any(isinf(bBrdf)) ||
      any(isnan(bBrdf)))
    return;
  ibl_a.xyz += a;
  ibl_bEnv += bEnv;
  ibl_bBrdf += bBrdf;
}

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  float cRender = texelFetch(ibl_uMisEnvShares, ivec2(ibl_fragPixel()), 0).r;
  int N = ibl_uPassSamples;
  int nEnv = int(round(cRender * float(N)));
  if (cRender > 0.0) nEnv = max(nEnv, 1);
  if (cRender < 1.0) nEnv = min(nEnv, N - 1);
  float cProbe = float(nEnv) / float(N);
  ibl_Dimensions brdfDims = ibl_dimensions(2u, nEnv, N - nEnv);
  int end = ibl_uFirst + ibl_uCount;
  for (int i = ibl_uFirst; i < min(end, nEnv); ++i)
    ibl_probeAdd(ibl_misEnvSample(ibl_probeEnvEntry(i), s, cRender < 1.0, true), cRender, cProbe);
  for (int i = max(ibl_uFirst, nEnv); i < end; ++i)
    ibl_probeAdd(ibl_misBrdfSample(ibl_sample2(brdfDims, i), s, cRender > 0.0), cRender, cProbe);
  ibl_outSum = ibl_a;
  ibl_outMoments = vec4(ibl_bEnv, 0.0);
  ibl_outProbe2 = vec4(ibl_bBrdf, 0.0);
  ibl_outProbe3 = vec4(0.0);
}
#endif
