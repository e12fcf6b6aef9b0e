#include "render/montecarlo/mis_control_variates.hpp"

#include <algorithm>
#include <cmath>

namespace ibl::render {

namespace {

// Window sums of the probe's terms by a summed-area table.
constexpr std::size_t kTerms = 10;  // aEE aEB aBB bEnv[3] bBrdf[3] samples
using Terms = std::array<double, kTerms>;

Terms termsOf(const MisControlPixel& p) {
  return {p.aEE, p.aEB, p.aBB, p.bEnv[0], p.bEnv[1], p.bEnv[2], p.bBrdf[0], p.bBrdf[1], p.bBrdf[2], p.samples};
}

}  // namespace

MisControlVariates solveMisControlVariates(const MisControlImage& probe, const std::vector<double>& envShare,
                                           int poolRadius) {
  const int w = probe.width, h = probe.height;
  std::vector<Terms> table(static_cast<std::size_t>(w + 1) * (h + 1));
  const auto at = [&](int x, int y) -> Terms& { return table[static_cast<std::size_t>(y) * (w + 1) + x]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const MisControlPixel& px = probe.pixels[static_cast<std::size_t>(y) * w + x];
      const Terms v = px.samples > 0 ? termsOf(px) : Terms{};
      for (std::size_t k = 0; k < kTerms; ++k)
        at(x + 1, y + 1)[k] = v[k] + at(x, y + 1)[k] + at(x + 1, y)[k] - at(x, y)[k];
    }

  MisControlVariates out;
  out.width = w;
  out.height = h;
  out.alphaEnv.assign(probe.pixels.size(), {0, 0, 0});
  out.alphaBrdf.assign(probe.pixels.size(), {0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (!(probe.pixels[i].samples > 0)) continue;
      const int x0 = std::max(0, x - poolRadius), x1 = std::min(w, x + poolRadius + 1);
      const int y0 = std::max(0, y - poolRadius), y1 = std::min(h, y + poolRadius + 1);
      Terms s{};
      for (std::size_t k = 0; k < kTerms; ++k) s[k] = at(x1, y1)[k] - at(x0, y1)[k] - at(x1, y0)[k] + at(x0, y0)[k];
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
