// Accumulation of one draw's samples (libcommon/render/accumulation.cpp reads it):
//   location 0: (sum of sample values rgb, number of samples)
//   location 1: (sum of squared shifted unit values rgb, number of NaN/Inf samples)
// A unit is what is independent between loop iterations: one sample, or the
// pair of the two-sample mis estimator (its value is the mean of the pair).
// A NaN or Inf sample is set to zero and counted (CONVENTIONS: Estimators).
// Squares are of (value - shift), the shift a per-pixel constant of the render (the
// technique's first sample, render/montecarlo/monte_carlo_passes): float squares of
// near-equal large values would otherwise cancel in the variance.
#include "common/random.glsl"
#include "render/lib/frame.glsl"

uniform int ibl_uFirst;  // first loop iteration of this draw (drawSplit)
uniform int ibl_uCount;  // loop iterations in this draw
uniform uint ibl_uPass;
uniform uint ibl_uSeed;
layout(location = 0) out vec4 ibl_outSum;
layout(location = 1) out vec4 ibl_outMoments;
uniform int ibl_uShifted;          // 0: no shift (the shift draws themselves, the mis probe)
uniform sampler2D ibl_uShift;      // rgb per pixel: the (first, two-sample mis: env) technique's shift
uniform sampler2D ibl_uShiftBrdf;  // two-sample mis: the BRDF technique's shift

struct ibl_Accum {
  vec3 sum;
  vec3 sumSquares;
  float samples;
  float nans;
  vec3 shift;
};

vec3 ibl_shiftOf(sampler2D shifts) {
  return ibl_uShifted != 0 ? texelFetch(shifts, ivec2(gl_FragCoord.xy), 0).rgb : vec3(0.0);
}

ibl_Accum ibl_accumStart() {
  return ibl_Accum(vec3(0.0), vec3(0.0), 0.0, 0.0, ibl_shiftOf(ibl_uShift));
}

// CONVENTIONS' key (pixel, pass, sample, seed).
uvec4 ibl_key(uint sampleIndex) {
  return uvec4(ibl_pixelIndex(), ibl_uPass, sampleIndex, ibl_uSeed);
}

#include "render/lib/sampler.glsl"

// c, or zero (counted) when any channel is NaN or infinite.
vec3 ibl_finite(vec3 c, inout ibl_Accum a) {
  if (any(isnan(c)) || any(isinf(c))) {
    a.nans += 1.0;
    return vec3(0.0);
  }
  return c;
}

// A unit of n samples whose mean value is v (already finite).
void ibl_addUnit(inout ibl_Accum a, vec3 v, float n) {
  a.sum += v * n;
  vec3 d = v - a.shift;
  a.sumSquares += d * d;
  a.samples += n;
}

void ibl_writeAccum(ibl_Accum a) {
  ibl_outSum = vec4(a.sum, a.samples);
  ibl_outMoments = vec4(a.sumSquares, a.nans);
}

// Integrand value of direction L toward the environment: f_r L_env cos.
vec3 ibl_integrand(vec3 L, vec3 mapDirection, ibl_Shading s) {
  return BRDF(L, s.V, s.N, s.X, s.Y) * ibl_mapRadiance(mapDirection) * max(dot(s.N, L), 0.0);
}
