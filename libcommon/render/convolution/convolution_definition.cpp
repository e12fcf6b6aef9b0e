#include "render/convolution/convolution_definition.hpp"

#include "render/convolution/convolution_draw_plan.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.hpp"
#include "gl/split_passes.hpp"

namespace ibl::render {

namespace {

// Loop iterations of an n x n loop (rows with their exit test, then cells with theirs).
long long squareIterations(long long rows, long long n) {
  return (rows + 1) + rows * (n + 1);
}

// Loop iterations a texel of band b adds beyond the texel loop's own, in a segment of `rows` rows.
long long bandIterations(const ConvolutionDefinition& d, std::size_t b, long long rows) {
  const int k = d.cells[b];
  if (k <= 1) return 0;
  const long long test = d.floors[b] > 0 ? squareIterations(d.testCells[b], d.testCells[b]) : 0;
  return test + squareIterations(std::min<long long>(rows, k), k);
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

int maxCellsPerSide(int faceSize, long long budget) {
  const long long byPrecision = kMaxCellsTimesFace / std::max(1, faceSize), byLoop = budget - 4;
  return static_cast<int>(std::max<long long>(1, std::min(byPrecision, byLoop)));
}

int cosineCells(int faceSize) {
  return std::max(1, (kCosineCellsPerFace + faceSize - 1) / std::max(1, faceSize));
}

int segmentRows(const ConvolutionDefinition& d, long long budget) {
  const int k = d.largest();
  if (k <= 1) return 1;
  const auto fits = [&](long long rows) {
    for (std::size_t b = 0; b < kProbeViews; ++b)
      if (farTexelIterations() + bandIterations(d, b, rows) > budget) return false;
    return true;
  };
  if (!fits(1))
    throw ToolError("",
                    "--convolution-definition " + std::to_string(k) + ": one row of " + std::to_string(k) +
                        " sub-cells exceeds the " + std::to_string(budget) + " loop iterations one draw may run",
                    kExitUsage);
  long long lo = 1, hi = k;
  while (lo < hi) {
    const long long mid = lo + (hi - lo + 1) / 2;
    if (fits(mid))
      lo = mid;
    else
      hi = mid - 1;
  }
  return static_cast<int>(lo);
}

int segments(const ConvolutionDefinition& d, long long budget) {
  const int rows = segmentRows(d, budget);
  return (d.largest() + rows - 1) / rows;
}

ConvolutionDefinition autoDefinition(const LobeWidth& lobe, int faceSize, double maxViewDegrees, int finestFaceSize) {
  ConvolutionDefinition d;
  const std::size_t n = kProbeViews;
  const int most = maxCellsPerSide(faceSize, gl::kDefaultIterationBudget);
  d.lobeRadius = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (b > 0 && kProbeViewDegrees[b] > maxViewDegrees) {
      d.cells[b] = 1;
      d.radii[b] = 0;
      continue;
    }
    // Both bounding views; the last band's upper one is the horizon view. A coarser level than
    // the map's own evaluates each texel at its power centroid, which sub-cells spread evenly
    // over the texel would undo (a bright texel in a corner of its block): there the rule stays
    // the bands' own views at kCellsPerLobe, without the horizon's.
    const bool coarse = finestFaceSize > 0 && faceSize < finestFaceSize;
    const std::size_t upper = coarse && b + 1 == n ? b : b + 1;
    const auto cells = [&](std::size_t v) {
      return coarse ? cellsForWidth(lobe.narrowWidth[v], faceSize, kCellsPerLobe) : viewCells(lobe, v, faceSize);
    };
    int k = std::max(cells(b), cells(upper));
    const double radius0 = std::max(lobe.radiusByView[b], lobe.radiusByView[upper]);
    const double floor = std::min(lobe.floorByView[b], lobe.floorByView[upper]);
    // The cosine's rule: on a cube coarser than kCosineCellsPerFace every texel, near the lobe or
    // not, needs that many cells per face side, and so does the flat test's T x T sum.
    const int cosine = cosineCells(finestFaceSize > 0 ? finestFaceSize : faceSize);
    const double radius = cosine > 1 ? 4 : radius0;
    k = std::max(k, cosine);
    d.capped = d.capped || k > most;
    d.cells[b] = std::min(k, most);
    d.radii[b] = radius;
    d.testCells[b] = std::max(cosine, static_cast<int>(std::ceil(d.cells[b] / kCellsPerLobe - 1e-9)));
    d.floors[b] = floor > 0 && d.testCells[b] < d.cells[b] && d.testCells[b] <= kMaxTestCells ? floor : 0;
    if (d.floors[b] == 0) d.testCells[b] = 1;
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
  if (k == 1) return budget;
  const int rows = segmentRows(d, budget);
  std::array<long long, kProbeViews> cost{};
  long long everyTexel = 0;
  for (std::size_t b = 0; b < kProbeViews; ++b) {
    cost[b] = bandIterations(d, b, rows);
    everyTexel = std::max(everyTexel, cost[b]);
  }
  // A texel no lane subdivides still costs the sub-cell loops' exit passes (farTexelIterations,
  // measured: tests/unit/gl_lane_probe_test), and so does the texel loop's own exit.
  const long long far = farTexelIterations();
  const long long worst = far + everyTexel;
  if (d.everywhere()) return std::max<long long>(1, (budget - far) / worst);
  std::array<long long, kProbeViews> near{};
  for (std::size_t b = 0; b < kProbeViews; ++b) near[b] = d.cells[b] > 1 ? lobeTexels(list, d.radii[b]) : 0;
  // The iterations of a draw's worst invocation for `count` texels: grows with count. llvmpipe's
  // limit is one counter per shader invocation, which runs up to kLanesPerInvocation pixels in
  // lockstep: a sub-cell loop runs while any lane is in it, so a texel costs the most any lane
  // spends on it, and neighbouring pixels (different mirror directions, even bands) subdivide
  // different texels. The sub-cells' share is then at most the sum over the lanes of each one's,
  // and at most every texel at the largest cost.
  const auto iterations = [&](long long count) {
    long long most = 0;
    for (std::size_t b = 0; b < kProbeViews; ++b) most = std::max(most, std::min(count, near[b]) * cost[b]);
    return far * (count + 1) + std::min(count * everyTexel, kLanesPerInvocation * most);
  };
  // The largest count within the budget, never below budget / worst (each texel subdivided).
  long long lo = std::max<long long>(1, (budget - far) / worst), hi = budget;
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
