// --level auto's plan rules without GL (render/convolution/level_plan): the cuts' region level is
// the coarsest whose texels are no wider than the lobe, the probe is the smallest render that
// resolves the lobe, the cut weight and floor follow the lobe's widths and albedo per view, and
// the walk over half-step levels finds the coarsest cut within, probing each level at most once.
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "metrics/image_metrics.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/convolution/level_plan.hpp"
#include "render/env_rotation.hpp"
#include "render/render_program.hpp"

namespace r = ibl::render;

namespace {

// A texel of level l at face size F is about pi / 2 / (F >> l) wide.
double texelWidth(int faceSize, int level) {
  return M_PI / 2 / (faceSize >> level);
}

// The largest angle between neighbouring pixels' mirror directions near the object's centre of a
// render whose longer side has `pixels` pixels (2 x their normals' angle, 2 halfExtent / pixels).
double mirrorStep(int width, int height, int pixels) {
  return 2 * 2 * r::kHalfHeight * std::max(1.0, static_cast<double>(width) / height) / pixels;
}

// The band views' widths; the horizon view (the last) as wide as the last band's.
r::LobeWidth widths(std::array<double, r::kProbeViews> narrow) {
  r::LobeWidth w;
  for (std::size_t b = 0; b < r::kBandViews; ++b) w.narrowWidth[b] = narrow[std::min(b, r::kProbeViews - 1)];
  return w;
}

// A map-space direction at `degrees` from +Z in the plane of +Z and +X.
glm::dvec3 fromZ(double degrees) {
  const double a = degrees * M_PI / 180;
  return {std::sin(a), 0, std::cos(a)};
}

}  // namespace

TEST(LevelPlan, RegionLevelIsTheCoarsestWhoseTexelsFitTheLobe) {
  for (int face : {64, 48, 24}) {
    const int coarsest = r::coarsestLevel(face);
    for (int level = 1; level <= coarsest; ++level) {
      const double w = texelWidth(face, level);
      EXPECT_EQ(r::cutRegionLevel(face, w, r::kLevelProbeSize), level) << face << " " << level;
      EXPECT_EQ(r::cutRegionLevel(face, w * (1 - 1e-9), r::kLevelProbeSize), level - 1) << face << " " << level;
    }
    EXPECT_EQ(r::cutRegionLevel(face, 10.0, r::kLevelProbeSize), coarsest);  // a lobe wider than any texel
    EXPECT_EQ(r::cutRegionLevel(face, 1e-4, r::kLevelProbeSize), 0);
  }
  EXPECT_EQ(r::cutRegionLevel(25, 10.0, r::kLevelProbeSize), 0);  // an odd face: one level
  // A probe larger than kMaxLevelProbeSize: no region, level 0 without a probe.
  EXPECT_EQ(r::cutRegionLevel(64, 10.0, r::kMaxLevelProbeSize), r::coarsestLevel(64));
  EXPECT_EQ(r::cutRegionLevel(64, 10.0, r::kMaxLevelProbeSize + 1), 0);
}

TEST(LevelPlan, ProbeIsTheSmallestRenderThatResolvesTheLobe) {
  for (auto [width, height] : {std::pair{64, 64}, {96, 48}, {40, 80}})
    for (double lobe : {0.02, 0.05, 0.1, 0.3}) {
      const int p = r::levelProbeSize(width, height, r::Camera::Ortho, lobe);
      ASSERT_GE(p, r::kLevelProbeSize);
      // kProbeSamplesPerLobe mirror directions per lobe width, and one pixel fewer would not do.
      EXPECT_LE(mirrorStep(width, height, p), lobe / r::kProbeSamplesPerLobe * (1 + 1e-9)) << width << " " << lobe;
      if (p > r::kLevelProbeSize) {
        EXPECT_GT(mirrorStep(width, height, p - 1), lobe / r::kProbeSamplesPerLobe) << width << " " << lobe;
      }
      // Persp: kPerspProbeFactor times the pixels (to the rounding of one).
      const int persp = r::levelProbeSize(width, height, r::Camera::Persp, lobe);
      EXPECT_NEAR(persp, std::max<double>(r::kLevelProbeSize, r::kPerspProbeFactor * p), r::kPerspProbeFactor);
    }
  EXPECT_EQ(r::levelProbeSize(64, 64, r::Camera::Ortho, 100.0), r::kLevelProbeSize);  // a wide lobe: the least
}

TEST(LevelPlan, ShrunkKeepsTheAspectAndNeverGrows) {
  EXPECT_EQ(r::shrunkTo(96, 48, 16), (r::ImageSize{16, 8}));
  EXPECT_EQ(r::shrunkTo(48, 96, 16), (r::ImageSize{8, 16}));
  EXPECT_EQ(r::shrunkTo(30, 20, 8), (r::ImageSize{8, 5}));  // 5.33 rounds to 5
  EXPECT_EQ(r::shrunkTo(30, 20, 64), (r::ImageSize{30, 20}));
  EXPECT_EQ(r::shrunkTo(1000, 1, 8), (r::ImageSize{8, 1}));  // each side at least 1
}

TEST(LevelPlan, CutWeightIsTheSquaredWidthRatioAtThePixelsView) {
  const std::array<double, r::kProbeViews> narrow = {0.1, 0.08, 0.05, 0.03, 0.02, 0.01};
  const r::CutWeight weight(widths(narrow), glm::dmat3(1.0), 0);
  const auto ratio = [&](double w) { return std::pow(narrow[0] / w, 2); };
  // The pixels reflecting toward a direction at psi from +Z see it at the view psi / 2.
  EXPECT_DOUBLE_EQ(weight(fromZ(0)), 1);
  EXPECT_NEAR(weight(fromZ(90)), ratio(narrow[1]), 1e-12);                          // view 45
  EXPECT_NEAR(weight(fromZ(160)), ratio(0.5 * narrow[2] + 0.5 * narrow[3]), 1e-9);  // view 80: halfway
  EXPECT_NEAR(weight(fromZ(45)), ratio(0.5 * narrow[0] + 0.5 * narrow[1]), 1e-9);   // view 22.5
  EXPECT_NEAR(weight(glm::dvec3(0, 0, -1)), ratio(narrow[5]), 1e-12);               // view 90: the last view's
  // Weights grow toward grazing views, never below 1 (a lobe wider there weighs 1).
  double last = 0;
  for (double psi = 0; psi <= 180; psi += 5) {
    EXPECT_GE(weight(fromZ(psi)), last) << psi;
    last = weight(fromZ(psi));
  }
  const r::CutWeight wider(widths({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}), glm::dmat3(1.0), 0);
  EXPECT_DOUBLE_EQ(wider(fromZ(120)), 1);
  // The view is taken in the world: a rotated map's direction weighs as its world direction.
  const glm::dmat3 rot = r::envToWorld(30, 75);
  const r::CutWeight rotated(widths(narrow), rot, 0);
  for (double psi : {10.0, 70.0, 150.0}) {
    const glm::dvec3 world = fromZ(psi);
    EXPECT_NEAR(rotated(glm::transpose(rot) * world), weight(world), 1e-9) << psi;
  }
  // Persp: the view spread adds to the angle before halving.
  const double spread = 20 * M_PI / 180;
  const r::CutWeight persp(widths(narrow), glm::dmat3(1.0), spread);
  EXPECT_NEAR(persp(fromZ(70)), weight(fromZ(90)), 1e-9);
}

TEST(LevelPlan, FloorRadianceIsRelMsesFloorOverTheSpheresAlbedo) {
  r::LobeWidth w;
  EXPECT_EQ(r::cutFloorRadiance(w), 0);  // no albedo: no floor
  // One albedo A at every view: the bands' shares of a sphere's pixels add up to 1.
  w.albedoByView.fill(0.5);
  EXPECT_NEAR(r::cutFloorRadiance(w), std::sqrt(ibl::kRelMseEpsilon) / 0.5, 1e-12);
  // Albedo in one band only: that band's share, cos^2 75 - cos^2 85.
  w.albedoByView.fill(0);
  w.albedoByView[2] = 1;
  const double share = std::pow(std::cos(75 * M_PI / 180), 2) - std::pow(std::cos(85 * M_PI / 180), 2);
  EXPECT_NEAR(r::cutFloorRadiance(w), std::sqrt(ibl::kRelMseEpsilon) / share, 1e-9);
  // The grazing band's share is cos^2 89.5.
  w.albedoByView.fill(0);
  w.albedoByView[5] = 1;
  EXPECT_NEAR(r::cutFloorRadiance(w), std::sqrt(ibl::kRelMseEpsilon) / std::pow(std::cos(89.5 * M_PI / 180), 2), 1e-6);
}

TEST(LevelPlan, SearchFindsTheCoarsestCutWithinAndProbesEachLevelOnce) {
  for (int region = 1; region <= 7; ++region) {
    const int top = 2 * region;
    // Cuts within up to half-step n = k (the coarser, the larger the error).
    for (int k = 0; k <= top + 2; ++k) {
      std::vector<int> probed;
      const int kept = r::searchCutLevel(region, [&](int n) {
        probed.push_back(n);
        return n <= k;
      });
      EXPECT_EQ(kept, k < 2 ? 0 : std::min(k, top)) << region << " " << k;
      ASSERT_FALSE(probed.empty());
      EXPECT_EQ(probed.front(), std::clamp(2 * (region - 2), 2, top)) << region << " " << k;
      EXPECT_EQ(std::set<int>(probed.begin(), probed.end()).size(), probed.size()) << region << " " << k;
      for (int n : probed) {
        EXPECT_GE(n, 2);
        EXPECT_LE(n, top);
      }
      // By whole levels, then one half step: at most the region's levels and one more.
      EXPECT_LE(static_cast<int>(probed.size()), region + 1) << region << " " << k;
    }
  }
}

TEST(LevelPlan, SearchKeepsTheLastCutWithinWhenTheErrorIsNotMonotone) {
  // Level 2 (n = 4) over, 1.5 (n = 3) within: from the start n = 6 (region 5) down to n = 4 over,
  // n = 2 within, then the half step n = 3, kept although n = 4 was over.
  std::vector<int> probed;
  const int kept = r::searchCutLevel(5, [&](int n) {
    probed.push_back(n);
    return n == 2 || n == 3;
  });
  EXPECT_EQ(kept, 3);
  EXPECT_EQ(probed, (std::vector<int>{6, 4, 2, 3}));
}
