// The convolution's block draw plan: each block's walk keeps every draw within the budget and
// fills it, the cursors cover the list exactly once, and the near texels include every texel
// the shader's float radius test subdivides (brute force over the pixels and texels).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "envmap/cube.hpp"
#include "render/convolution/convolution_draw_plan.hpp"
#include "render/convolution/convolution_pixels.hpp"

namespace r = ibl::render;

namespace {

std::vector<r::NearTexel> randomNear(std::mt19937& rng, long long texels) {
  std::vector<r::NearTexel> near;
  std::uniform_int_distribution<int> cells(2, 400), tests(0, 3), gap(1, 300);
  for (long long k = gap(rng); k < texels; k += gap(rng)) {
    const int t = tests(rng);
    near.push_back({static_cast<int>(k), cells(rng), t == 0 ? 0 : t * 5});
  }
  return near;
}

// The step after `at` toward `end`: one row of a near texel or one far texel.
r::Cursor oneStep(const std::vector<r::NearTexel>& near, r::Cursor at) {
  for (const r::NearTexel& t : near)
    if (t.index == at.texel) return at.row + 1 < t.cells ? r::Cursor{at.texel, at.row + 1} : r::Cursor{at.texel + 1, 0};
  return {at.texel + 1, 0};
}

}  // namespace

TEST(ConvolutionDrawPlan, WalksStayWithinTheBudgetFillItAndCoverTheRange) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const long long texels = 20000;
    const auto near = randomNear(rng, texels);
    const long long budget = trial % 2 ? 32768 : 65535;
    const r::Cursor end{texels - 100, 0};
    r::Cursor at{100, 0};
    long long total = 0, draws = 0;
    while (!(at == end)) {
      const r::Cursor to = r::advance(near, at, end, budget);
      ASSERT_TRUE(to.texel > at.texel || (to.texel == at.texel && to.row > at.row)) << "no progress";
      const long long cost = r::drawIterations(near, at, to);
      ASSERT_LE(cost, budget) << "trial " << trial << " draw " << draws;
      // Filled: one more row or texel would not fit.
      if (!(to == end)) {
        ASSERT_GT(r::drawIterations(near, at, oneStep(near, to)), budget);
      }
      total += cost - r::farTexelIterations();  // less each draw's exit pass
      at = to;
      ++draws;
    }
    // Rows split across draws cost their texel's overhead again; the far texels and cells do not.
    EXPECT_GE(total, r::drawIterations(near, {100, 0}, end) - r::farTexelIterations());
  }
}

TEST(ConvolutionDrawPlan, NearTexelsHoldEveryTexelTheShaderSubdivides) {
  ibl::CubeMap cube(16, 3);
  for (auto& face : cube.faces)
    for (float& v : face) v = 1.0f;
  r::NormalCone all;
  all.halfAngle = M_PI;
  const r::TexelList list = r::convolutionTexels(cube, glm::dmat3(1.0), all, r::ConvolutionOrder::Linear);
  r::ConvolutionDefinition d;
  d.cells = {3, 5, 9, 17, 33, 33};
  d.radii = {0.02, 0.05, 0.1, 0.2, 0.3, 0.3};
  d.floors = {0, 0.1, 0, 0, 0, 0};
  d.testCells = {1, 2, 1, 1, 1, 1};
  d.lobeRadius = 0.3;
  for (const char* camera : {"ortho", "persp"}) {
    ibl::render::RenderSettings s;
    s.width = 21, s.height = 14;
    s.camera = std::string(camera) == "ortho" ? r::Camera::Ortho : r::Camera::Persp;
    const auto pixels = r::sphereShadingPixels(s);
    const auto plan = r::ConvolutionDrawPlan::build(d, list, pixels, s.width, s.height);
    ASSERT_TRUE(plan.has_value());
    long long subdivided = 0;
    for (const r::ShadingPixel& p : pixels) {
      // The shader's test in float: band by N.V, acos(dot(centre, mirror)) < radius + asin(sin alpha).
      const float nv = static_cast<float>(p.nv);
      int band = 0;
      for (std::size_t i = 1; i < r::kProbeViews; ++i)
        if (nv <= static_cast<float>(std::cos(r::kProbeViewDegrees[i] * M_PI / 180))) band = static_cast<int>(i);
      const glm::vec3 m(p.mirror);
      const auto& near = plan->near((p.y / r::kLaneBlockHeight) * plan->blocksWide() + p.x / r::kLaneBlockWidth);
      for (std::size_t k = 0; k < list.texels.size(); ++k) {
        const auto& t = list.texels[k];
        const float c = glm::dot(glm::vec3(t.world[0], t.world[1], t.world[2]), m);
        if (!(std::acos(std::clamp(c, -1.0f, 1.0f)) < static_cast<float>(d.radii[band]) + std::asin(t.sinHalfAngle)))
          continue;
        ++subdivided;
        const auto it =
            std::find_if(near.begin(), near.end(), [&](const r::NearTexel& n) { return n.index == int(k); });
        ASSERT_NE(it, near.end()) << camera << " pixel " << p.x << "," << p.y << " texel " << k;
        EXPECT_GE(it->cells, d.cells[band]);
        if (d.floors[band] > 0) {
          EXPECT_GE(it->testCells, d.testCells[band]);
        }
      }
    }
    EXPECT_GT(subdivided, 100);
    // And not everything: the plan's point is that most texels are far from a block's lanes.
    EXPECT_LT(plan->nearCount(),
              static_cast<long long>(list.texels.size()) * plan->blocksWide() * plan->blocksHigh() / 4);
  }
}
