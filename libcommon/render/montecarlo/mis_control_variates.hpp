#pragma once
// --mis-heuristic optimal: the per-pixel a_t of Kondapaneni et al. 2019's optimal MIS weights
// in their direct form (docs/mis.md, "Optimal weights"). The render's value of a sample is
// v = a_env + a_brdf + (f - a_env p_env - a_brdf p_brdf) / q, q the render's mixture density:
// unbiased for any a, since each p_t integrates to 1; the variance is least at a = A^-1 b,
// A_ik = int p_i p_k / q, b_i = int f p_i / q (per colour channel). A probe independent of the
// render (shaders/render/mis_probe.frag, IBL_MIS_PROBE_CONTROL) estimates A and b; here they
// are pooled over a window of object pixels and solved. GL-free.
#include <array>
#include <vector>

#include "render/montecarlo/window_sums.hpp"

namespace ibl::render {

struct MisControlPixel {
  double aEE = 0, aEB = 0, aBB = 0;  // sums of the A terms
  std::array<double, 3> bEnv{}, bBrdf{};
  double samples = 0;  // 0: background
};

using MisControlImage = ProbeGrid<MisControlPixel>;

struct MisControlVariates {
  int width = 0, height = 0;
  std::vector<std::array<float, 3>> alphaEnv, alphaBrdf;  // per pixel, row 0 at the top
  std::size_t solvedPixels = 0;                           // object pixels with a non-zero a
};

// a per pixel; envShare[i] is the render's c_env at pixel i. A pixel that draws one technique
// only keeps a = 0 (its value is f / p_t whatever a is), and so does one whose
// pooled A is singular (the two densities proportional, or one zero) keeps a = 0: the balance
// heuristic.
MisControlVariates solveMisControlVariates(const MisControlImage& probe, const std::vector<double>& envShare,
                                           int poolRadius = 2,
                                           std::pmr::memory_resource* memory = std::pmr::get_default_resource());

}  // namespace ibl::render
