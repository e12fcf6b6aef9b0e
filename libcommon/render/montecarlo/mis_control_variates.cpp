#include "render/montecarlo/mis_control_variates.hpp"

#include <algorithm>
#include <cmath>

namespace ibl::render {

namespace {

using Pooled = WindowSums<10>;  // aEE aEB aBB bEnv[3] bBrdf[3] samples

Pooled::Values termsOf(const MisControlPixel& p) {
  if (!(p.samples > 0)) return {};
  return {p.aEE, p.aEB, p.aBB, p.bEnv[0], p.bEnv[1], p.bEnv[2], p.bBrdf[0], p.bBrdf[1], p.bBrdf[2], p.samples};
}

}  // namespace

MisControlVariates solveMisControlVariates(const MisControlImage& probe, const std::vector<double>& envShare,
                                           int poolRadius, std::pmr::memory_resource* memory) {
  const int w = probe.width, h = probe.height;
  const Pooled pooled(
      w, h, [&](int x, int y) { return termsOf(probe.pixels[static_cast<std::size_t>(y) * w + x]); }, memory);

  MisControlVariates out;
  out.width = w;
  out.height = h;
  out.alphaEnv.assign(probe.pixels.size(), {0, 0, 0});
  out.alphaBrdf.assign(probe.pixels.size(), {0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (!(probe.pixels[i].samples > 0)) continue;
      const Pooled::Values s = pooled.window(x, y, poolRadius);
      const double n = s[9];
      if (!(n > 0)) continue;
      const double aEE = s[0] / n, aEB = s[1] / n, aBB = s[2] / n;
      // One technique alone: v = f / p_t whatever a is; a stays 0.
      if (!(envShare[i] > 0 && envShare[i] < 1)) continue;
      const double det = aEE * aBB - aEB * aEB;
      // Relative to the diagonal: near-proportional densities leave a a guess of noise.
      if (!(det > 1e-9 * aEE * aBB)) continue;
      bool solved = false;
      for (int c = 0; c < 3; ++c) {
        const double bE = s[3 + c] / n, bB = s[6 + c] / n;
        const double alphaE = (aBB * bE - aEB * bB) / det;
        const double alphaB = (aEE * bB - aEB * bE) / det;
        if (!std::isfinite(alphaE) || !std::isfinite(alphaB)) continue;
        out.alphaEnv[i][c] = static_cast<float>(alphaE);
        out.alphaBrdf[i][c] = static_cast<float>(alphaB);
        solved |= alphaE != 0 || alphaB != 0;
      }
      out.solvedPixels += solved;
    }
  return out;
}

}  // namespace ibl::render
