// The convolution's sub-cell definition: definition auto's bands, and the
// bound on texels near a pixel's lobe that sizes the draws under the loop limit.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "envmap/cube.hpp"
#include "render/convolution/convolution_definition.hpp"
#include "render/convolution/convolution_draw_plan.hpp"

namespace r = ibl::render;

namespace {

r::TexelList fullList(int f) {
  ibl::CubeMap cube(f, 3);
  for (auto& face : cube.faces)
    for (float& v : face) v = 1.0f;
  r::NormalCone all;
  all.halfAngle = M_PI;
  return r::convolutionTexels(cube, glm::dmat3(1.0), all, r::ConvolutionOrder::Linear);
}

}  // namespace

TEST(ConvolutionDefinition, BandsTakeTheLargerOfTheirViews) {
  r::LobeWidth lobe;
  lobe.narrowWidth = {0.5, 0.2, 0.07, 0.03, 0.02, 0.015, 0.012};  // the last: the horizon view
  lobe.radiusByView = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  lobe.radius = 0.7;
  const r::ConvolutionDefinition d = r::autoDefinition(lobe, 32);  // 2/F = 0.0625
  EXPECT_EQ(d.cells[0], r::cellsForWidth(0.2, 32));                // 2
  EXPECT_EQ(d.cells[1], r::cellsForWidth(0.07, 32));               // 4
  EXPECT_EQ(d.cells[2], r::cellsForWidth(0.03, 32));               // 9
  EXPECT_EQ(d.cells[3], r::cellsForWidth(0.02, 32));               // 13
  EXPECT_EQ(d.cells[4], r::cellsForWidth(0.015, 32));              // 17
  // The last band closes at the horizon view (89.99 degrees), whose mirror direction lies
  // 1.7e-4 rad above the horizon, within a quarter of 0.012: 8 cells per width.
  EXPECT_EQ(d.cells[5], r::cellsForWidth(0.012, 32, r::kHorizonCellsPerLobe));  // 42
  EXPECT_EQ(d.cells[5], 42);
  EXPECT_EQ(d.cells[1], 4);
  EXPECT_EQ(d.largest(), 42);
  EXPECT_EQ(d.bulk(), 4);
  EXPECT_DOUBLE_EQ(d.radii[0], 0.2);  // the larger of its two views'
  EXPECT_DOUBLE_EQ(d.radii[4], 0.6);
  EXPECT_DOUBLE_EQ(d.radii[5], 0.7);
  EXPECT_DOUBLE_EQ(d.lobeRadius, 0.7);
  EXPECT_FALSE(d.everywhere());
  EXPECT_EQ(r::definitionText(d), "0:2 45:4 75:9 85:13 88:17 89.5:42");
  EXPECT_FALSE(d.capped);
  // Bands beyond the image's largest view angle stay at 1 (no pixel takes them).
  const r::ConvolutionDefinition sphere = r::autoDefinition(lobe, 32, 80.0);
  EXPECT_EQ(r::definitionText(sphere), "0:2 45:4 75:9 85:1 88:1 89.5:1");
  EXPECT_DOUBLE_EQ(sphere.lobeRadius, 0.4);
  lobe.narrowWidth[3] = 1e-4;  // wants 2500 cells per side
  const r::ConvolutionDefinition capped = r::autoDefinition(lobe, 32);
  EXPECT_EQ(capped.cells[3], 2500);  // within 2^18 / 32 = 8192: not capped
  EXPECT_FALSE(capped.capped);
  lobe.narrowWidth[3] = 1e-5;  // wants 25000
  const r::ConvolutionDefinition fine = r::autoDefinition(lobe, 32);
  EXPECT_TRUE(fine.capped);
  EXPECT_EQ(fine.cells[3], 8192);
  EXPECT_EQ(fine.cells[2], 8192);
  EXPECT_EQ(fine.cells[1], 4);
  EXPECT_EQ(r::maxCellsPerSide(128, 32768), 2048);                   // 2^18 / 128
  EXPECT_EQ(r::maxCellsPerSide(4, 32768), 32764);                    // one row of cells: 1 + 2 + (K + 1) <= 32768
  EXPECT_EQ(r::segmentRows(r::uniformDefinition(180), 32768), 180);  // 1 + 181 + 180 x 181 = 32762
  EXPECT_EQ(r::segments(r::uniformDefinition(180), 32768), 1);
  EXPECT_EQ(r::segmentRows(r::uniformDefinition(181), 32768), 179);  // 1 + 180 + 179 x 182 = 32759
  EXPECT_EQ(r::segments(r::uniformDefinition(181), 32768), 2);
  EXPECT_EQ(r::segments(r::uniformDefinition(2000), 32768), 125);  // 16 rows of 2000
  EXPECT_THROW(r::segmentRows(r::uniformDefinition(40000), 32768), ibl::ToolError);
  EXPECT_TRUE(r::uniformDefinition(3).everywhere());
  EXPECT_EQ(r::uniformDefinition(3).largest(), 3);
}

TEST(ConvolutionDefinition, LobeTexelBoundHoldsForAnyMirrorDirection) {
  // Brute force: the texels the shader subdivides for a mirror direction R are those with
  // angle(centre, R) < radius + half-angle; their count never exceeds the bound.
  for (int f : {8, 16}) {
    const r::TexelList list = fullList(f);
    for (double radius : {0.05, 0.2, 0.6}) {
      const long long bound = r::lobeTexels(list, radius);
      std::mt19937 rng(7);
      std::normal_distribution<double> n;
      long long most = 0;
      for (int trial = 0; trial < 300; ++trial) {
        const glm::dvec3 m = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
        long long count = 0;
        for (const auto& t : list.texels) {
          const double c = glm::dot(glm::dvec3(t.world[0], t.world[1], t.world[2]), m);
          if (std::acos(std::clamp(c, -1.0, 1.0)) < radius + std::asin(t.sinHalfAngle)) ++count;
        }
        most = std::max(most, count);
      }
      EXPECT_LE(most, bound) << f << " " << radius;
      EXPECT_GT(most, 0);
      EXPECT_LT(bound, static_cast<long long>(list.texels.size())) << f << " " << radius;
    }
    EXPECT_EQ(r::lobeTexels(list, 4.0), static_cast<long long>(list.texels.size()));
  }
}

TEST(ConvolutionDefinition, DrawsStayUnderTheBudget) {
  const r::TexelList list = fullList(32);
  const long long budget = 32768;
  // A texel costs farTexelIterations() (llvmpipe counts the exit passes of the sub-cell loops no lane
  // enters) and the texel loop's exit as much; uniform K: per texel far + (K + 1) + K (K + 1).
  const long long far = r::farTexelIterations();
  EXPECT_EQ(far, 5);
  EXPECT_EQ(r::texelsPerDraw(r::uniformDefinition(1), list, budget), budget);
  EXPECT_EQ(r::texelsPerDraw(r::uniformDefinition(4), list, budget), (budget - far) / (far + 5 + 20));
  // Lobe-local: the sub-cells of an invocation's 16 lanes together (each lane's near texels may
  // differ), at most every texel at K; never fewer texels than uniform K.
  const long long lanes = r::kLanesPerInvocation;
  r::ConvolutionDefinition d = r::uniformDefinition(4);
  d.lobeRadius = 0.1;
  d.radii.fill(0.1);
  const long long near = r::lobeTexels(list, d.lobeRadius);
  const auto lobe = [&](long long n) { return far * (n + 1) + std::min(n * 25, lanes * std::min(n, near) * 25); };
  const long long count = r::texelsPerDraw(d, list, budget);
  EXPECT_LE(lobe(count), budget);
  EXPECT_GT(lobe(count + 1), budget);
  EXPECT_GE(count, (budget - far) / (far + 25));
  // A narrower lobe: more texels than uniform K.
  r::ConvolutionDefinition narrow = d;
  narrow.lobeRadius = 0.01;
  narrow.radii.fill(0.01);
  const long long few = r::lobeTexels(list, narrow.lobeRadius);
  const long long narrowCount = r::texelsPerDraw(narrow, list, budget);
  EXPECT_LE(far * (narrowCount + 1) + lanes * std::min(narrowCount, few) * 25, budget);
  EXPECT_GT(narrowCount, (budget - far) / (far + 25));
  // Per band: a band of fewer cells but a wider radius may be the worst pixel.
  r::ConvolutionDefinition bands = d;
  bands.cells = {2, 2, 2, 4, 4, 4};
  bands.radii = {0.5, 0.5, 0.5, 0.1, 0.1, 0.1};
  bands.lobeRadius = 0.5;
  const long long wide = r::lobeTexels(list, 0.5);
  const long long mixed = r::texelsPerDraw(bands, list, budget);
  const auto worst = [&](long long n) {
    return far * (n + 1) + std::min(n * 25, lanes * std::max(std::min(n, wide) * 9, std::min(n, near) * 25));
  };
  EXPECT_LE(worst(mixed), budget);
  EXPECT_GT(worst(mixed + 1), budget);
  // Above 180 a texel's K x K is split in segments of rows; a draw holds texels of one segment.
  const long long rows = r::segmentRows(r::uniformDefinition(200), budget);
  EXPECT_EQ(r::texelsPerDraw(r::uniformDefinition(200), list, budget),
            (budget - far) / (far + (rows + 1) + rows * 201));
}

TEST(ConvolutionDefinition, TheHorizonsRuleDoublesTheCellsWhereTheHorizonCutsTheLobe) {
  // GGX alpha 0.3's narrow widths at a 32-face cube (2/F = 0.0625): 0.25 rad gives K = 1 by the
  // quarter-width rule alone, which left a plane at 89 degrees 4.1% low. Where the mirror
  // direction lies within w / 4 of the horizon (88 degrees: 0.035 rad < 0.0625) it takes 8.
  EXPECT_EQ(r::cellsPerLobe(85.0, 0.25), r::kCellsPerLobe);  // 0.087 rad above
  EXPECT_EQ(r::cellsPerLobe(88.0, 0.25), r::kHorizonCellsPerLobe);
  EXPECT_EQ(r::cellsPerLobe(89.99, 0.001), r::kHorizonCellsPerLobe);  // 1.7e-4 rad above
  EXPECT_EQ(r::cellsPerLobe(89.5, 0.001), r::kCellsPerLobe);          // 8.7e-3 rad above
  r::LobeWidth lobe;
  lobe.narrowWidth = {0.6, 0.45, 0.3, 0.27, 0.26, 0.2526, 0.2437};
  lobe.radiusByView.fill(2.8);
  EXPECT_EQ(r::definitionText(r::autoDefinition(lobe, 32)), "0:1 45:1 75:1 85:2 88:2 89.5:3");
}

TEST(ConvolutionDefinition, FlatTestOnlyWhereTheBrdfHasAFloor) {
  r::LobeWidth lobe;
  lobe.narrowWidth = {0.01, 0.01, 0.005, 0.005, 0.005, 0.005};
  lobe.radiusByView = {0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
  lobe.floorByView = {0.06, 0.06, 0.05, 0.0, 0.06, 0.06, 0.06};
  const r::ConvolutionDefinition d = r::autoDefinition(lobe, 32, 80.0);
  EXPECT_EQ(r::definitionText(d), "0:25 45:50 75:50 85:1 88:1 89.5:1");
  EXPECT_DOUBLE_EQ(d.floors[0], 0.06);
  EXPECT_DOUBLE_EQ(d.floors[1], 0.05);  // the smaller of its views'
  EXPECT_EQ(d.floors[2], 0.0);          // one view has none
  EXPECT_EQ(d.testCells[0], 7);         // ceil(25 / 4)
  EXPECT_EQ(d.testCells[1], 13);
  EXPECT_EQ(d.testCells[2], 1);
  // The test's loop counts in the draw bound: 5 (a texel's passes, farTexelIterations) + (13 + 1) +
  // 13 x 14 + (50 + 1) + 50 x 51.
  EXPECT_EQ(r::segmentRows(d, 2802), 50);
  EXPECT_EQ(r::segmentRows(d, 2801), 49);
}
