#pragma once
// --mis-env-fraction per-pixel: each pixel's split of two-sample mis's N samples per pass
// (docs/mis.md, "Per-pixel allocation"). A short probe (shaders/render/mis_probe.frag) sums,
// per pixel, the second moment M(c) of the one-sample estimator for each candidate share c
// of environment samples, from samples of the half-and-half mixture, and the means two-sample's
// variance needs over two independent halves of its samples. Here, GL-free:
//  - per probe pixel and candidate c, the two-sample variance per sample
//    V(c) = M - c mu_env^2 - (1 - c) mu_brdf^2 (mu_env the environment technique's mean,
//    mu_brdf = (I - c mu_env) / (1 - c): deterministic counts remove the one-sample estimator's
//    choice of technique), each square the product of the halves' estimates (unbiased), over
//    I^2 + 0.01 (CONVENTIONS' relMSE);
//  - those relative variances pooled over a (2r + 1)^2 window of probe pixels (r = 2: 25 probe
//    pixels, 10 x 10 render pixels). Pooling the variances, not the sums they come from, keeps
//    the pixels' spread out of them: a window across a sun's terminator is not rated as noisy.
//    Per candidate the window's largest pixel value is left out: one pixel's rare sample does
//    not set its neighbours' split;
//  - per pixel and count k = 0..N (c = k / N, interpolated between candidates) that variance and
//    the cost per sample cost(k / N) of the cost model;
//  - the allocation that minimises (sum of v) x (sum of cost) over the image, the inverse of the
//    efficiency: each pixel's argmin of v + lambda cost for a log grid of lambda, and the image-wide
//    fixed shares, the best product of all wins.
// No timer is read: the allocation depends on the probe's seed and the model only.
#include <array>
#include <string>
#include <vector>

#include "render/montecarlo/mis_allocation.hpp"
#include "render/montecarlo/window_sums.hpp"

namespace ibl::render {

// The candidate shares c_j the probe evaluates (mis_probe.frag's ibl_kShares, same order).
inline constexpr std::array<double, 11> kMisShareCandidates{0,       1.0 / 16, 1.0 / 8, 1.0 / 4,   3.0 / 8, 1.0 / 2,
                                                            5.0 / 8, 3.0 / 4,  7.0 / 8, 15.0 / 16, 1};

// One pixel's probe sums.
struct MisProbePixel {
  std::array<double, kMisShareCandidates.size()> secondMoment{};  // sum of y^2 / (q_j q0) (+Inf: unreachable)
  // Per half of the samples (even and odd indices, as many draws of each technique in each): the
  // sums of y p_env / (q_j q0), the environment technique's mean (j = 1..9; 0 at c = 0 and the
  // half's sum of y / q0 at c = 1 by definition), and of y / q0.
  std::array<std::array<double, kMisShareCandidates.size()>, 2> envMean{};
  std::array<double, 2> sum{};
  double samples = 0;  // 0: background
};

using MisProbeImage = ProbeGrid<MisProbePixel>;

struct MisPixelAllocation {
  int samplesPerPass = 0;
  std::vector<int> envSamples;  // n_env per probe pixel, row 0 at the top (background: the default split)
  double meanEnvShare = 0.5;    // over object pixels
  // The model's estimate of the efficiency gain over a fixed half-and-half split (>= 1 when it
  // is among the candidates), and "k:pixels ..." of the counts over object pixels.
  double estimatedGain = 1;
  std::string histogram;
  std::string report() const;  // for brdfibl:misProbe
};

// Counts k the render may give a pixel: 0..N, less N under a compensated table (a BRDF sample
// in every pass, docs/mis.md); N >= 2 there (checkMisAllocation refuses N = 1).
std::vector<int> admissibleEnvCounts(int samplesPerPass, bool compensatedTable);

// A per-candidate value (M or S) at share c by linear interpolation (+Inf if a bracketing value is).
double interpolateAtShare(const std::array<double, kMisShareCandidates.size()>& m, double c);

// The allocation for a render of samplesPerPass per pass; poolRadius r of the window; memory for
// the working set (mis keeps it in a HugePageArena).
MisPixelAllocation allocateMisPerPixel(const MisProbeImage& probe, int samplesPerPass, bool compensatedTable,
                                       const MisSampleCost& cost, int poolRadius = 2,
                                       std::pmr::memory_resource* memory = std::pmr::get_default_resource());

}  // namespace ibl::render
