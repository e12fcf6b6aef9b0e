#pragma once
// From the accumulation targets (shaders/render/lib/accumulate.glsl) to images:
// the mean per object pixel, the background where no sample was taken, the
// per-pixel variance of the mean (from squares about a per-pixel shift, exact
// in double given the float sums), and the NaN/Inf count. Every sample is one
// unit, independent of the others: with i.i.d. samples the variance of the mean
// is the sample variance over n; two-sample mis has two kinds of samples, and
// its variance is sum_t n_t Var_t / n^2 from each kind's own moments.
#include <cstdint>

#include "image/image.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

struct Accumulation {
  Image sum;         // RGBA: rgb sum of sample values, a = sample count
  Image moments;     // RGBA: rgb sum of squared unit values, a = NaN/Inf count
  Image background;  // RGBA: the environment behind background pixels
  // Two-sample mis: each technique's moments apart (moments then holds the env
  // samples' squares). envSum: rgb sum of env sample values, a = env samples;
  // brdfSquares: rgb sum of squared BRDF sample values. Both empty otherwise.
  Image envSum;
  Image brdfSquares;
  // The per-pixel shifts the squares are taken about (rgb; empty: 0): moments and brdfSquares hold
  // sums of (value - shift)^2, so near-equal large values keep their spread in float. shift: the
  // (two-sample mis: env) technique's, shiftBrdf: two-sample mis' BRDF technique's.
  Image shift;
  Image shiftBrdf;
};

struct Resolved {
  Image colour;    // RGBA: the estimate on the object, the background elsewhere (alpha 0 if transparent)
  Image variance;  // RGB: variance of each object pixel's mean (0 elsewhere)
  std::uint64_t nanCount = 0;
  // Object pixels whose float sums overflowed (a sample value above about 1.8e19 squares past
  // FLT_MAX): their variance is +Inf (and their colour, if the sum itself overflowed).
  std::uint64_t overflowPixels = 0;
  std::uint64_t objectPixels = 0;
  double samples = 0;  // over all object pixels
};

Resolved resolve(const Accumulation& accumulation, Background background);

}  // namespace ibl::render
