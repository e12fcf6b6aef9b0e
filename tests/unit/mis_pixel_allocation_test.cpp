// The per-pixel mis allocation and the optimal weights' a_t from probe sums, on the CPU
// (libcommon/render/montecarlo/mis_pixel_allocation, mis_control_variates).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "render/montecarlo/mis_control_variates.hpp"
#include "render/montecarlo/mis_pixel_allocation.hpp"

namespace r = ibl::render;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A probe pixel of `samples` whose halves each sum `half`, and whose candidate share c has the
// per-sample second moment m(c) (+Inf: unreachable) and, per half, the environment technique's
// mean e(c) summed over the half's samples.
template <typename M, typename E>
r::MisProbePixel probePixel(double samples, double half, M m, E e) {
  r::MisProbePixel p;
  p.samples = samples;
  p.sum = {half, half};
  for (std::size_t j = 0; j < r::kMisShareCandidates.size(); ++j) {
    const double c = r::kMisShareCandidates[j];
    p.secondMoment[j] = m(c) * samples;
    p.envMean[0][j] = p.envMean[1][j] = e(c);
  }
  return p;
}

// A probe pixel of mean I whose one-sample second moment at share c is I^2 (1 + a / c + b / (1 - c)):
// a > 0, a part only environment samples reach well (c = 0 cannot reach it); b > 0, the BRDF's.
// Both techniques' means equal: two-sample takes off I^2.
r::MisProbePixel pixel(double mean, double a, double b, double samples = 8) {
  return probePixel(
      samples, mean * samples / 2,
      [&](double c) {
        return (c == 0 && a > 0) || (c == 1 && b > 0)
                   ? kInf
                   : mean * mean * (1 + (a > 0 ? a / c : 0) + (b > 0 ? b / (1 - c) : 0));
      },
      [&](double) { return mean * samples / 2; });
}

r::MisProbeImage image(int w, int h, const r::MisProbePixel& left, const r::MisProbePixel& right) {
  r::MisProbeImage img{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.pixels.push_back(x < w / 2 ? left : right);
  return img;
}

}  // namespace

TEST(MisPixelAllocation, ALoneProbePixelsEventDoesNotSetItsNeighboursSplit) {
  // A field where BRDF samples do best (M grows as 1 / (1 - c)), and pixels whose second
  // moment at small c carries a rare environment-only part (A / (c + 1/16): finite at c = 0, as one
  // sample of a sun in a near-delta lobe's tail makes it). One such pixel alone is left out of its
  // windows: every pixel keeps brdf-is's count. A 3 x 3 block of them is a feature their windows
  // confirm: its centre takes environment samples (and, as the block's variance dominates the
  // image's, the field the cheaper half split).
  const auto event = [](double amount) {
    return probePixel(
        8, 4, [=](double c) { return c == 1 ? kInf : 1 + 1 / (1 - c) + amount / (c + 1.0 / 16); },
        [](double) { return 4.0; });
  };
  const r::MisProbePixel field = event(0), spike = event(50);
  r::MisProbeImage lone{16, 16, {}};
  lone.pixels.assign(16 * 16, field);
  lone.pixels[8 * 16 + 8] = spike;
  for (const int k : r::allocateMisPerPixel(lone, 16, false, r::kMisSampleCost, 1).envSamples) EXPECT_EQ(k, 0);
  r::MisProbeImage block = lone;
  for (int y = 7; y <= 9; ++y)
    for (int x = 7; x <= 9; ++x) block.pixels[static_cast<std::size_t>(y) * 16 + x] = spike;
  const r::MisPixelAllocation b = r::allocateMisPerPixel(block, 16, false, r::kMisSampleCost, 1);
  EXPECT_GT(b.envSamples[8 * 16 + 8], 0) << b.report();
}

TEST(MisPixelAllocation, AdmissibleCountsFollowTheCandidatesAndTheCompensationRule) {
  EXPECT_EQ(r::admissibleEnvCounts(16, false), (std::vector<int>{0, 1, 2, 4, 6, 8, 10, 12, 14, 15, 16}));
  EXPECT_EQ(r::admissibleEnvCounts(16, true), (std::vector<int>{0, 1, 2, 4, 6, 8, 10, 12, 14, 15}));
  EXPECT_EQ(r::admissibleEnvCounts(2, false), (std::vector<int>{0, 1, 2}));
}

TEST(MisPixelAllocation, InterpolatesAndKeepsUnreachableShares) {
  std::array<double, 11> m{};
  for (std::size_t j = 0; j < m.size(); ++j) m[j] = static_cast<double>(j);
  EXPECT_DOUBLE_EQ(r::interpolateAtShare(m, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(r::interpolateAtShare(m, 5.0 / 16), 3.5);  // between 1/4 and 3/8
  m[10] = kInf;
  EXPECT_TRUE(std::isinf(r::interpolateAtShare(m, 31.0 / 32)));
  EXPECT_DOUBLE_EQ(r::interpolateAtShare(m, 15.0 / 16), 9.0);
}

TEST(MisPixelAllocation, EachHalfGetsTheTechniqueItNeeds) {
  // Left: only BRDF samples do well (b large), right: only environment samples (a large).
  const r::MisProbeImage img = image(32, 8, pixel(1, 0.0, 20), pixel(1, 20, 0.0));
  const r::MisPixelAllocation a = r::allocateMisPerPixel(img, 16, false, r::kMisSampleCost, 1);
  EXPECT_EQ(a.envSamples[2 * 32 + 2], 0);    // left, far from the border: all BRDF
  EXPECT_EQ(a.envSamples[2 * 32 + 29], 16);  // right: all environment
  EXPECT_GT(a.estimatedGain, 1.5);
  // Under a compensated table the all-environment pixels keep one BRDF sample.
  const r::MisPixelAllocation c = r::allocateMisPerPixel(img, 16, true, r::kMisSampleCost, 1);
  EXPECT_EQ(c.envSamples[2 * 32 + 29], 15);
  for (const int k : c.envSamples) EXPECT_LE(k, 15);
}

TEST(MisPixelAllocation, CostDecidesBetweenEqualVariances) {
  // Both techniques equally good (a = b): the cheaper environment sample wins the pixel's tilt.
  const r::MisProbeImage img = image(8, 8, pixel(1, 1, 1), pixel(1, 1, 1));
  const r::MisPixelAllocation a = r::allocateMisPerPixel(img, 16, false, r::kMisSampleCost, 1);
  for (const int k : a.envSamples) EXPECT_GT(k, 8);
  r::MisSampleCost flat;
  flat.brdf = 1;
  const r::MisPixelAllocation b = r::allocateMisPerPixel(img, 16, false, flat, 1);
  for (const int k : b.envSamples) EXPECT_EQ(k, 8);  // symmetric: the half split
}

TEST(MisPixelAllocation, PixelsTheProbeSawNothingAtTakeTheCommonCount) {
  // Left: a dark window (mean 0); right: environment samples do best. The dark pixels take the
  // image's most common count; with nothing seen anywhere, every pixel keeps ceil(N / 2).
  const r::MisProbeImage img = image(16, 4, pixel(0, 0, 0), pixel(1, 20, 0.0));
  const r::MisPixelAllocation a = r::allocateMisPerPixel(img, 6, false, r::kMisSampleCost, 1);
  for (const int k : a.envSamples) EXPECT_EQ(k, 6);
  const r::MisProbeImage dark = image(16, 4, pixel(0, 0, 0), r::MisProbePixel{});
  for (const int k : r::allocateMisPerPixel(dark, 6, false, r::kMisSampleCost, 1).envSamples) EXPECT_EQ(k, 3);
}

TEST(MisPixelAllocation, TwoSampleCountsStratifyTechniquesWithDisjointSupports) {
  // Half the integral (I_A = 1/2) only environment samples reach, half (I_B) only BRDF samples, each
  // sampled exactly: M(c) = I_A^2 / c + I_B^2 / (1 - c), the environment technique's mean I_A / c.
  // One-sample mixing keeps a variance M - I^2 > 0; two-sample's fixed counts leave none at any
  // interior c. With no variance seen, the share of M counted as unresolved decides: the least
  // M(c) x cost(c), c = 5/8 (1.07 x 1.75 against 1 x 2 at 1/2 and 4.27 x 1.125 at the cheapest,
  // 15/16), never an extreme (+Inf).
  const r::MisProbePixel p = probePixel(
      8, 4, [](double c) { return c == 0 || c == 1 ? kInf : 0.25 / c + 0.25 / (1 - c); },
      [](double c) { return c == 0 ? 0 : 0.5 / c * 4; });
  const r::MisPixelAllocation a = r::allocateMisPerPixel(image(8, 8, p, p), 16, false, r::kMisSampleCost, 1);
  for (const int k : a.envSamples) EXPECT_EQ(k, 10);
}

TEST(MisPixelAllocation, ASingleTechniquesCheaperProgramWinsWhenMixingGainsLess) {
  // Both techniques' means equal (two-sample takes off I^2) and v(c) = g(c): least at c = 1/16
  // (0.9 against 1 at c = 0). Under mis's costs (BRDF 2) 1 of 16 from the environment wins:
  // 0.9 x 1.9375 < 1 x 2. When brdf-is's own program costs 1.5, all BRDF samples win.
  const r::MisProbePixel p = probePixel(
      8, 4, [](double c) { return 1 + (c == 0   ? 1
                                       : c == 1 ? 5
                                                : 0.9 + 2 * (c - 1.0 / 16)); },
      [](double) { return 4.0; });
  const r::MisProbeImage img = image(8, 8, p, p);
  for (const int k : r::allocateMisPerPixel(img, 16, false, {1, 2, 1, 2}, 1).envSamples) EXPECT_EQ(k, 1);
  for (const int k : r::allocateMisPerPixel(img, 16, false, {1, 2, 1, 1.5}, 1).envSamples) EXPECT_EQ(k, 0);
}

TEST(MisPixelAllocation, NeighboursThatDifferInWhatEnvironmentSamplesFindExactlyAddNoVariance) {
  // A sun only environment samples reach, sampled exactly (M += S^2 / c, its mean S / c), and a
  // sky both reach, BRDF samples better (M += 2 B^2 / (1 - c), B / (1 - c) the BRDF technique's
  // mean, unreachable at c = 1): each pixel's two-sample variance is B^2 / (1 - c), least near
  // c = 0. In a checkerboard of sunny (S = 10) and shadowed (S = 0) pixels a window's pooled sums
  // would count the pixels' spread of S (a variance S^2 / 4c, least at c = 1) and give every
  // pixel environment samples; pooling each pixel's own variance keeps them on the BRDF side.
  const auto pixel = [](double sun) {
    return probePixel(
        8, (sun + 1) * 4, [&](double c) { return (c == 0 && sun > 0) || c == 1 ? kInf : sun * sun / c + 2 / (1 - c); },
        [&](double c) { return c == 0 ? 0 : sun / c * 4; });
  };
  r::MisProbeImage img{8, 8, {}};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) img.pixels.push_back(pixel((x + y) % 2 ? 10 : 0));
  const r::MisPixelAllocation a = r::allocateMisPerPixel(img, 16, false, r::kMisSampleCost, 1);
  for (const int k : a.envSamples) EXPECT_LE(k, 4);
}

TEST(MisControlVariates, SolvesTheTwoByTwoSystemPerChannel) {
  // A = [[2, 1], [1, 3]], b = A (a_env, a_brdf) for a = (1, 2), (-1, 0.5), (0, 0).
  r::MisControlPixel p;
  p.samples = 4;
  p.aEE = 2 * 4;
  p.aEB = 1 * 4;
  p.aBB = 3 * 4;
  const double ae[3] = {1, -1, 0}, ab[3] = {2, 0.5, 0};
  for (int c = 0; c < 3; ++c) {
    p.bEnv[c] = (2 * ae[c] + 1 * ab[c]) * 4;
    p.bBrdf[c] = (1 * ae[c] + 3 * ab[c]) * 4;
  }
  const r::MisControlImage img{3, 1, {p, p, p}};
  const r::MisControlVariates cv = r::solveMisControlVariates(img, {0.5, 0.5, 0.5}, 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(cv.alphaEnv[1][c], ae[c], 1e-6);
    EXPECT_NEAR(cv.alphaBrdf[1][c], ab[c], 1e-6);
  }
  EXPECT_EQ(cv.solvedPixels, 3u);
}

TEST(MisControlVariates, OneTechniqueOrProportionalDensitiesKeepBalance) {
  r::MisControlPixel p;
  p.samples = 1;
  p.aEE = p.aEB = p.aBB = 1;  // p_env = p_brdf: A singular
  p.bEnv = {1, 1, 1};
  p.bBrdf = {1, 1, 1};
  r::MisControlPixel q = p;
  q.aBB = 2;  // regular, but the pixels below draw one technique only
  const r::MisControlVariates cv = r::solveMisControlVariates({3, 1, {p, q, q}}, {0.5, 1.0, 0.0}, 0);
  for (std::size_t i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(cv.alphaEnv[i][c], 0.0f);
      EXPECT_EQ(cv.alphaBrdf[i][c], 0.0f);
    }
  EXPECT_EQ(cv.solvedPixels, 0u);
}
