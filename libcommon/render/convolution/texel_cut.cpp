#include "render/convolution/texel_cut.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

#include "core/error.hpp"
#include "envmap/env_weighting.hpp"

namespace ibl::render {

TexelCuts::TexelCuts(const std::vector<CubeMap>& levels, const std::vector<PowerCentroids>& centroids, int regionLevel,
                     double floorRadiance, const std::function<double(const glm::dvec3&)>& weight) {
  if (levels.empty() || centroids.size() != levels.size())
    throw ToolError("", "internal: a texel cut needs the power centroids of every level it may use");
  const int region = std::clamp(regionLevel, 0, static_cast<int>(levels.size()) - 1);
  // Each level's texel powers (luminance x solid angle), levels 1 to the region's (level 0's spread is 0).
  std::vector<std::vector<double>> powers(region + 1);
  for (int l = 0; l <= region; ++l) {
    const CubeMap& cube = levels[l];
    const int f = faceSizes_.emplace_back(cube.faceSize);
    if (l == 0) continue;
    const cube::FaceSolidAngles solidAngles(f);
    powers[l].assign(static_cast<std::size_t>(cube::kFaces) * f * f, 0.0);
    for (int face = 0; face < cube::kFaces; ++face)
      for (int j = 0; j < f; ++j)
        for (int i = 0; i < f; ++i) {
          const double y = texelMeasure(cube.texel(face, i, j), cube.channels, EnvWeighting::Luminance);
          if (y > 0) powers[l][(static_cast<std::size_t>(face) * f + j) * f + i] = y * solidAngles.at(i, j);
        }
  }
  for (std::size_t l = 0; l <= static_cast<std::size_t>(region); ++l) {
    const int f = faceSizes_[l];
    if (centroids[l].faceSize != f) throw ToolError("", "internal: power centroids of another face size");
    std::vector<double>& s = spreads_.emplace_back(static_cast<std::size_t>(cube::kFaces) * f * f, 0.0);
    if (l == 0) continue;  // a level-0 texel is one point of its own
    // The region whose power the spread is taken relative to: the texel's ancestor at the region level.
    const int up = region - static_cast<int>(l), g = faceSizes_[region];
    const cube::FaceSolidAngles regionSolidAngles(g);
    for (int face = 0; face < cube::kFaces; ++face)
      for (int j = 0; j < f; ++j)
        for (int i = 0; i < f; ++i) {
          const std::size_t k = (static_cast<std::size_t>(face) * f + j) * f + i;
          const double p = powers[l][k];
          if (!(p > 0)) continue;
          const double regionPower = powers[region][(static_cast<std::size_t>(face) * g + (j >> up)) * g + (i >> up)] +
                                     floorRadiance * regionSolidAngles.at(i >> up, j >> up);
          const glm::dvec3& m = centroids[l].at(face, i, j);
          // P - |m|^2 / P >= 0 but for rounding (|m| <= P: a sum of P_k times unit vectors).
          const double length = std::sqrt(glm::dot(m, m));
          s[k] = std::max(0.0, p - length * length / p) / regionPower * (length > 0 ? weight(m / length) : 1.0);
        }
  }
}

double TexelCuts::spread(const CutTexel& t) const {
  const int f = faceSizes_[t.level];
  return spreads_[t.level][(static_cast<std::size_t>(t.face) * f + t.j) * f + t.i];
}

double TexelCuts::uniformSpread(int level) const {
  double sum = 0;
  for (double s : spreads_.at(level)) sum += s;
  return sum;
}

std::vector<CutTexel> TexelCuts::cut(double budget) const {
  const int top = regionLevel();
  using Entry = std::pair<double, CutTexel>;
  // Largest spread first; equal spreads in a fixed order, so the cut is deterministic.
  const auto later = [](const Entry& a, const Entry& b) {
    if (a.first != b.first) return a.first < b.first;
    return std::tie(a.second.level, a.second.face, a.second.j, a.second.i) >
           std::tie(b.second.level, b.second.face, b.second.j, b.second.i);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> open(later);
  std::vector<CutTexel> done;
  double total = 0;
  const int f = faceSizes_[top];
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < f; ++j)
      for (int i = 0; i < f; ++i) {
        const CutTexel t{top, face, i, j};
        const double s = spread(t);
        total += s;
        open.push({s, t});
      }
  while (!open.empty() && total > budget && open.top().first > 0) {
    const CutTexel t = open.top().second;
    total -= open.top().first;
    open.pop();
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const CutTexel child{t.level - 1, t.face, 2 * t.i + di, 2 * t.j + dj};
        const double s = spread(child);
        total += s;
        open.push({s, child});
      }
  }
  for (; !open.empty(); open.pop()) done.push_back(open.top().second);
  std::sort(done.begin(), done.end(), [](const CutTexel& a, const CutTexel& b) {
    return std::tie(a.level, a.face, a.j, a.i) < std::tie(b.level, b.face, b.j, b.i);
  });
  return done;
}

}  // namespace ibl::render
