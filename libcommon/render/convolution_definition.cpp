#include "render/convolution_definition.hpp"

#include <algorithm>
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
  d.lobeRadius = 4;
  return d;
}

int maxCellsPerSide(long long budget) {
  int k = 1;
  while (1 + cellIterations(k + 1) <= budget) ++k;
  return k;
}

ConvolutionDefinition autoDefinition(const LobeWidth& lobe, int faceSize) {
  ConvolutionDefinition d;
  const std::size_t n = kProbeViewDegrees.size();
  const int most = maxCellsPerSide(gl::kDefaultIterationBudget);
  for (std::size_t b = 0; b < n; ++b) {
    int k = cellsForWidth(lobe.narrowWidth[b], faceSize);
    if (b + 1 < n) k = std::max(k, cellsForWidth(lobe.narrowWidth[b + 1], faceSize));
    d.capped = d.capped || k > most;
    d.cells[b] = std::min(k, most);
  }
  d.lobeRadius = lobe.radius;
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
  const long long near = lobeTexels(list, d.lobeRadius);
  // count texels of which at most `near` are subdivided: count + min(count, near) cells' iterations.
  if (near * worst >= budget) return budget / worst;
  return std::max(budget / worst, budget - near * cellIterations(k));
}

}  // namespace ibl::render
