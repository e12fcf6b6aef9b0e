// The texel cut of --level auto (render/convolution/texel_cut): a cut is a partition of the level-0 texels
// whose summed spread meets its budget, a smaller budget never coarsens it, it is fine where the
// light is spread and bright and coarse where it is dim or one point, and the per-direction
// weight refines where it is larger; its texel list keeps the map's power.
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "render/convolution/convolution_texels.hpp"
#include "render/convolution/power_centroids.hpp"
#include "render/convolution/texel_cut.hpp"

namespace r = ibl::render;
using ibl::CubeMap;

namespace {

constexpr int kFace = 16;

struct Levels {
  std::vector<CubeMap> levels;
  std::vector<r::PowerCentroids> centroids;
};

Levels levelsOf(const CubeMap& cube) {
  Levels l;
  l.levels.push_back(cube);
  l.centroids.push_back(r::levelZeroCentroids(cube));
  while (l.levels.back().faceSize > 1) {
    l.levels.push_back(r::coarserLevel(l.levels.back()));
    l.centroids.push_back(r::coarserCentroids(l.centroids.back()));
  }
  return l;
}

// A dim sky of slowly varying radiance with a bright 4 x 4 patch on +Z (4 x 4 texels) and one bright texel on +X.
CubeMap sky() {
  CubeMap c(kFace, 3);
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < kFace; ++j)
      for (int i = 0; i < kFace; ++i)
        for (int ch = 0; ch < 3; ++ch) c.texel(face, i, j)[ch] = 0.05f + 0.01f * ((i + 2 * j + face) % 5);
  for (int j = 4; j < 8; ++j)
    for (int i = 8; i < 12; ++i)
      for (int ch = 0; ch < 3; ++ch) c.texel(4, i, j)[ch] = 40.0f + (i + j) % 3;
  for (int ch = 0; ch < 3; ++ch) c.texel(0, 5, 9)[ch] = 500.0f;
  return c;
}

const auto kNoWeight = [](const glm::dvec3&) { return 1.0; };

// How many times the cut covers each level-0 texel.
std::map<std::tuple<int, int, int>, int> coverage(const std::vector<r::CutTexel>& cut) {
  std::map<std::tuple<int, int, int>, int> n;
  for (const r::CutTexel& t : cut) {
    const int s = 1 << t.level;
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) ++n[{t.face, t.i * s + i, t.j * s + j}];
  }
  return n;
}

double spreadOf(const r::TexelCuts& cuts, const std::vector<r::CutTexel>& cut) {
  double sum = 0;
  for (const r::CutTexel& t : cut) sum += cuts.spread(t);
  return sum;
}

}  // namespace

TEST(TexelCut, IsAPartitionWithinItsBudgetAndFinerForSmallerBudgets) {
  const Levels l = levelsOf(sky());
  for (int region : {4, 2}) {
    const r::TexelCuts cuts(l.levels, l.centroids, region, 0.0, kNoWeight);
    std::size_t previous = 0;
    const auto at = [&](int level) { return cuts.uniformSpread(std::min(level, region)); };
    for (const double budget : {at(4), at(3), std::sqrt(at(3) * at(2)), at(2), at(1), 0.0}) {
      const std::vector<r::CutTexel> cut = cuts.cut(budget);
      const auto n = coverage(cut);
      ASSERT_EQ(n.size(), 6u * kFace * kFace) << region << " " << budget;
      for (const auto& [texel, count] : n) ASSERT_EQ(count, 1);
      for (const r::CutTexel& t : cut) ASSERT_LE(t.level, region);
      EXPECT_LE(spreadOf(cuts, cut), budget * (1 + 1e-12) + 1e-300);
      EXPECT_GE(cut.size(), previous);
      previous = cut.size();
    }
    // Budget 0: every texel that spreads its light is split down to level 0, and no other.
    for (const r::CutTexel& t : cuts.cut(0)) EXPECT_TRUE(t.level == 0 || cuts.spread(t) == 0);
  }
}

TEST(TexelCut, RefinesTheBrightSpreadLightAndKeepsTheDimCoarseBelowTheFloor) {
  const Levels l = levelsOf(sky());
  // A floor far above the sky's radiance: the dim faces' error counts against it (absolute), and
  // level 2's summed spread takes fewer texels than level 2 has, the bright patch fine.
  const r::TexelCuts absolute(l.levels, l.centroids, 4, 10.0, kNoWeight);
  const std::vector<r::CutTexel> cut = absolute.cut(absolute.uniformSpread(2));
  EXPECT_LT(cut.size(), 6u * 4 * 4 / 2);
  const auto count = [](const std::vector<r::CutTexel>& c, bool patch, int finest) {
    int n = 0;
    for (const r::CutTexel& t : c) {
      const int s = 1 << t.level;
      const bool inPatch = t.face == 4 && t.i * s < 12 && (t.i + 1) * s > 8 && t.j * s < 8 && (t.j + 1) * s > 4;
      n += inPatch == patch && t.level <= finest && (patch || t.face != 4);
    }
    return n;
  };
  EXPECT_GE(count(cut, true, 2), 1);
  EXPECT_EQ(count(cut, false, 2), 0);
  // The lone bright texel on +X carries its face's power at one point: its coarse texel has all
  // of the face's light in one direction, so it is not split for its sake.
  for (const r::CutTexel& t : cut) {
    if (t.face == 0) {
      EXPECT_GE(t.level, 3);
    }
  }
  // No floor: each face's light relative to its own (region level 4: the face), so the dim faces
  // are cut as finely as their spread asks, finer than under the floor.
  const r::TexelCuts relative(l.levels, l.centroids, 4, 0.0, kNoWeight);
  EXPECT_GT(count(relative.cut(relative.uniformSpread(2)), false, 2), 0);
}

TEST(TexelCut, AWeightRefinesWhereItIsLarger) {
  const Levels l = levelsOf(sky());
  const auto behind = [](const glm::dvec3& d) { return d.z < -0.5 ? 16.0 : 1.0; };
  const r::TexelCuts plain(l.levels, l.centroids, 4, 0.0, kNoWeight);
  const r::TexelCuts weighted(l.levels, l.centroids, 4, 0.0, behind);
  const auto onMinusZ = [](const std::vector<r::CutTexel>& cut) {
    int n = 0;
    for (const r::CutTexel& t : cut) n += t.face == 5;
    return n;
  };
  const auto a = plain.cut(plain.uniformSpread(2)), b = weighted.cut(weighted.uniformSpread(2));
  EXPECT_GT(onMinusZ(b), onMinusZ(a));
}

TEST(TexelCut, ItsTexelListKeepsThePower) {
  const Levels l = levelsOf(sky());
  const r::TexelCuts cuts(l.levels, l.centroids, 4, 0.0, kNoWeight);
  const r::NormalCone all{{0, 0, 1}, M_PI};
  const r::TexelList full = r::convolutionTexels(l.levels[0], glm::dmat3(1.0), all, r::ConvolutionOrder::Linear);
  const auto cut = cuts.cut(cuts.uniformSpread(3));
  const r::TexelList list =
      r::convolutionTexels(l.levels, l.centroids, cut, glm::dmat3(1.0), all, r::ConvolutionOrder::Luminance);
  ASSERT_EQ(list.texels.size(), cut.size());
  double a = 0, b = 0;
  for (const auto& t : full.texels) a += r::texelPower(t);
  for (std::size_t k = 0; k < list.texels.size(); ++k) {
    b += r::texelPower(list.texels[k]);
    if (k > 0) {
      EXPECT_GE(r::texelPower(list.texels[k - 1]), r::texelPower(list.texels[k]));
    }
  }
  EXPECT_NEAR(b / a, 1.0, 1e-6);
  EXPECT_EQ(list.faceSize, kFace >> cut.front().level);
}
