#include "render/convolution_definition.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.hpp"
#include "gl/split_passes.hpp"

namespace ibl::render {

namespace {

// Loop iterations a texel of n x n cells adds beyond the texel loop's own.
long long cellIterations(int n) {
  return n > 1 ? (n + 1) + static_cast<long long>(n) * (n + 1) : 0;
}

}  // namespace

int ConvolutionDefinition::largest() const {
  return *std::max_element(cells.begin(), cells.end());
}

ConvolutionDefinition uniformDefinition(int k) {
  ConvolutionDefinition d;
  d.cells.fill(k);
  d.radii.fill(4);
  d.lobeRadius = 4;
  return d;
}

int maxCellsPerSide(long long budget) {
  int k = 1;
  while (1 + cellIterations(k + 1) <= budget) ++k;
  return k;
}

ConvolutionDefinition autoDefinition(const LobeWidth& lobe, int faceSize, double maxViewDegrees) {
  ConvolutionDefinition d;
  const std::size_t n = kProbeViews;
  const int most = maxCellsPerSide(gl::kDefaultIterationBudget);
  d.lobeRadius = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (b > 0 && kProbeViewDegrees[b] > maxViewDegrees) {
      d.cells[b] = 1;
      d.radii[b] = 0;
      continue;
    }
    int k = cellsForWidth(lobe.narrowWidth[b], faceSize);
    double radius = lobe.radiusByView[b];
    if (b + 1 < n) {
      k = std::max(k, cellsForWidth(lobe.narrowWidth[b + 1], faceSize));
      radius = std::max(radius, lobe.radiusByView[b + 1]);
    }
    d.capped = d.capped || k > most;
    d.cells[b] = std::min(k, most);
    d.radii[b] = radius;
    d.lobeRadius = std::max(d.lobeRadius, radius);
  }
  return d;
}

std::string definitionText(const ConvolutionDefinition& d) {
  std::string text;
  for (std::size_t b = 0; b < d.cells.size(); ++b) {
    char part[32];
    std::snprintf(part, sizeof part, "%s%g:%d", b ? " " : "", kProbeViewDegrees[b], d.cells[b]);
    text += part;
  }
  return text;
}

long long lobeTexels(const TexelList& list, double lobeRadius) {
  double maxHalfAngle = 0, minSolidAngle = 4 * M_PI;
  for (const ConvolutionTexel& t : list.texels) {
    maxHalfAngle = std::max(maxHalfAngle, std::asin(std::min(1.0, static_cast<double>(t.sinHalfAngle))));
    minSolidAngle = std::min(minSolidAngle, static_cast<double>(t.solidAngle));
  }
  const auto n = static_cast<long long>(list.texels.size());
  const double r = std::min(M_PI, lobeRadius + 2 * maxHalfAngle);
  if (n == 0 || !(minSolidAngle > 0) || r >= M_PI) return n;
  const double cap = 2 * M_PI * (1 - std::cos(r));
  return std::min<long long>(n, static_cast<long long>(std::ceil(cap / minSolidAngle)));
}

long long texelsPerDraw(const ConvolutionDefinition& d, const TexelList& list, long long budget) {
  const int k = d.largest();
  const long long worst = 1 + cellIterations(k);
  if (worst > budget)
    throw ToolError("",
                    "--convolution-definition " + std::to_string(k) + ": " +
                        std::to_string(static_cast<long long>(k) * k) + " sub-cells per texel exceed the " +
                        std::to_string(budget) + " loop iterations one draw may run",
                    kExitUsage);
  if (d.everywhere() || k == 1) return budget / worst;
  std::array<long long, kProbeViews> near{};
  for (std::size_t b = 0; b < kProbeViews; ++b) near[b] = d.cells[b] > 1 ? lobeTexels(list, d.radii[b]) : 0;
  // The iterations of a draw's worst invocation for `count` texels: grows with count. llvmpipe's
  // limit is one counter per shader invocation, which runs up to kLanesPerInvocation pixels in
  // lockstep: a sub-cell loop runs while any lane is in it, so a texel costs the most any lane
  // spends on it, and neighbouring pixels (different mirror directions, even bands) subdivide
  // different texels. The sub-cells' share is then at most the sum over the lanes of each one's,
  // and at most every texel at the largest K.
  const long long everyTexel = cellIterations(k);
  const auto iterations = [&](long long count) {
    long long most = 0;
    for (std::size_t b = 0; b < kProbeViews; ++b)
      most = std::max(most, std::min(count, near[b]) * cellIterations(d.cells[b]));
    return count + std::min(count * everyTexel, kLanesPerInvocation * most);
  };
  // The largest count within the budget, never below budget / worst (each texel subdivided at K).
  long long lo = std::max<long long>(1, budget / worst), hi = budget;
  while (lo < hi) {
    const long long mid = lo + (hi - lo + 1) / 2;
    if (iterations(mid) <= budget)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

}  // namespace ibl::render
