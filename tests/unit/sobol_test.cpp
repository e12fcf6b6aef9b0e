// The Sobol sampler's CPU twin (libcommon/core/sobol.hpp): the sequence against its textbook
// definition, the (0, 2)-sequence's stratification before and after scrambling and shuffling,
// the hashed scramble's fairness, and independent, unbiased estimates across seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.hpp"
#include "core/sobol.hpp"
#include "render/montecarlo/sobol_list_draws.hpp"

using namespace ibl;

namespace {

std::array<std::uint32_t, 3> seedsOf(std::uint32_t s) {
  const rng::U4 h = rng::pcg4d({s, 17u, 23u, 0x736f626cu});
  return {h[0], h[1], h[2]};
}

// Every elementary interval of area 2^-k (2^-a by 2^-(k-a), a = 0..k) holds exactly one point.
bool isNet(const std::vector<sobol::U2>& points, int k) {
  if (points.size() != (std::size_t(1) << k)) return false;
  for (int a = 0; a <= k; ++a) {
    const int b = k - a;
    std::vector<char> seen(std::size_t(1) << k, 0);
    for (const auto& p : points) {
      const std::uint32_t x = a == 0 ? 0 : p[0] >> (32 - a), y = b == 0 ? 0 : p[1] >> (32 - b);
      if (seen[(std::size_t(x) << b) | y]++) return false;
    }
  }
  return true;
}

// Sobol dimension 1 from its direction numbers: v_0 = 2^31, v_{k+1} = v_k ^ (v_k >> 1).
std::uint32_t sobol1ByDirectionNumbers(std::uint32_t i) {
  std::uint32_t v = 1u << 31u, x = 0;
  for (; i != 0; i >>= 1u, v ^= v >> 1u)
    if (i & 1u) x ^= v;
  return x;
}

}  // namespace

TEST(Sobol, DimensionsAreVanDerCorputAndPascalsMatrix) {
  EXPECT_EQ(sobol::sobol2(0), (sobol::U2{0u, 0u}));
  EXPECT_EQ(sobol::sobol2(1), (sobol::U2{1u << 31u, 1u << 31u}));
  EXPECT_EQ(sobol::sobol2(2), (sobol::U2{1u << 30u, 3u << 30u}));  // 0.25, 0.75
  EXPECT_EQ(sobol::sobol2(3), (sobol::U2{3u << 30u, 1u << 30u}));  // 0.75, 0.25
  for (std::uint32_t t = 0; t < 100000; ++t) {
    const std::uint32_t i = t < 50000 ? t : rng::pcg4d({t, 1, 2, 3})[0];
    ASSERT_EQ(sobol::sobol2(i)[1], sobol1ByDirectionNumbers(i)) << i;
    std::uint32_t reversed = 0;
    for (int b = 0; b < 32; ++b) reversed |= ((i >> b) & 1u) << (31 - b);
    ASSERT_EQ(sobol::sobol2(i)[0], reversed) << i;
  }
}

TEST(Sobol, FirstPowersOfTwoAreNetsUpTo2To16) {
  std::vector<sobol::U2> points;
  for (int k = 0; k <= 16; ++k) {
    while (points.size() < (std::size_t(1) << k))
      points.push_back(sobol::sobol2(static_cast<std::uint32_t>(points.size())));
    EXPECT_TRUE(isNet(points, k)) << "first 2^" << k << " points";
  }
  // The check itself: 256 independent random points are not a net.
  std::vector<sobol::U2> random;
  for (std::uint32_t i = 0; i < 256; ++i) {
    const rng::U4 r = rng::pcg4d({i, 5, 6, 7});
    random.push_back({r[0], r[1]});
  }
  EXPECT_FALSE(isNet(random, 8));
}

TEST(Sobol, ScrambledAndShuffledAlignedBlocksStayNets) {
  for (std::uint32_t seed : {0u, 1u, 77u, 123456789u}) {
    const auto seeds = seedsOf(seed);
    for (int k : {1, 4, 8, 12, 16}) {
      for (std::uint32_t block : {0u, 1u, 13u}) {
        std::vector<sobol::U2> points;
        const std::uint32_t first = block << k;
        for (std::uint32_t i = 0; i < (1u << k); ++i) points.push_back(sobol::sobolOwen2(first + i, seeds));
        EXPECT_TRUE(isNet(points, k)) << "seed " << seed << " block " << block << " of 2^" << k;
      }
    }
  }
}

TEST(Sobol, ScrambleFlipsAreFairCoinsIndependentAcrossPrefixes) {
  // Owen's scramble flips digit k by an independent fair coin per prefix of k digits. Over
  // 8000 seeds, each level's flip must be 1 half the time, two prefixes' flips must agree half
  // the time, and the flip must not depend on the digits below (|z| < 5 everywhere).
  constexpr int kSeeds = 8000;
  double worst = 0;
  for (int k = 0; k < 24; ++k) {
    for (std::uint32_t a = 0; a < 4; ++a) {
      const std::uint32_t pa = k == 0 ? 0 : rng::pcg4d({a, std::uint32_t(k), 1, 2})[0] >> (32 - k);
      // The other prefix differs in its last digit or its first: the hardest pairs for a hash.
      const std::uint32_t pb = k == 0 ? 0 : pa ^ (a % 2 ? 1u : 1u << (k - 1));
      const std::uint32_t va = (k == 0 ? 0 : pa << (32 - k)) | (0x5bd1e995u >> k);
      const std::uint32_t vb = (k == 0 ? 0 : pb << (32 - k)) | (0x1b873593u >> k);
      long ones = 0, agree = 0;
      for (std::uint32_t t = 0; t < kSeeds; ++t) {
        const std::uint32_t s = rng::pcg4d({t, 7, 8, 9})[0];
        const std::uint32_t fa = ((sobol::owenScramble(va, s) ^ va) >> (31 - k)) & 1u;
        const std::uint32_t fb = ((sobol::owenScramble(vb, s) ^ vb) >> (31 - k)) & 1u;
        const std::uint32_t low = va ^ (rng::pcg4d({t, 3, 3, 3})[0] >> (k + 1));
        ASSERT_EQ(((sobol::owenScramble(low, s) ^ low) >> (31 - k)) & 1u, fa) << "digit " << k << " read lower digits";
        ones += fa;
        agree += fa == fb;
      }
      for (long c : {ones, k == 0 ? kSeeds / 2 : agree})
        worst = std::max(worst, std::fabs(c - kSeeds * 0.5) / std::sqrt(kSeeds * 0.25));
    }
  }
  EXPECT_LT(worst, 5.0);
}

TEST(Sobol, EstimatesAcrossSeedsAreUnbiasedUncorrelatedAndBetterThanRandom) {
  // f(x, y) = x^2 + x y + exp(-y): integral 1/3 + 1/4 + 1 - 1/e.
  const double exact = 1.0 / 3 + 0.25 + 1 - std::exp(-1.0);
  const auto f = [](double x, double y) { return x * x + x * y + std::exp(-y); };
  constexpr int kSeeds = 512, kPoints = 256;
  std::vector<double> pair0, pair1;
  double mcVar = 0;
  for (std::uint32_t s = 0; s < kSeeds; ++s) {
    for (int pair = 0; pair < 2; ++pair) {
      const auto seeds = seedsOf(s * 2 + pair);
      double sum = 0;
      for (std::uint32_t i = 0; i < kPoints; ++i) {
        const sobol::U2 p = sobol::sobolOwen2(i, seeds);
        sum += f((p[0] + 0.5) / 4294967296.0, (p[1] + 0.5) / 4294967296.0);
      }
      (pair == 0 ? pair0 : pair1).push_back(sum / kPoints - exact);
    }
    const rng::U4 r = rng::pcg4d({s, 1, 1, 1});
    const double v = f(r[0] / 4294967296.0, r[1] / 4294967296.0) - exact;
    mcVar += v * v / kSeeds;
  }
  const auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x / v.size();
    return m;
  };
  const double m0 = mean(pair0), m1 = mean(pair1);
  double var0 = 0, var1 = 0, lag = 0, cross = 0;
  for (int s = 0; s < kSeeds; ++s) {
    var0 += (pair0[s] - m0) * (pair0[s] - m0);
    var1 += (pair1[s] - m1) * (pair1[s] - m1);
    cross += (pair0[s] - m0) * (pair1[s] - m1);
    if (s > 0) lag += (pair0[s] - m0) * (pair0[s - 1] - m0);
  }
  const double bound = 4 / std::sqrt(double(kSeeds));
  EXPECT_LT(std::fabs(m0), 4 * std::sqrt(var0 / kSeeds) / std::sqrt(double(kSeeds)));
  EXPECT_LT(std::fabs(lag / var0), bound) << "consecutive seeds correlated";
  EXPECT_LT(std::fabs(cross / std::sqrt(var0 * var1)), bound) << "two dimension pairs correlated";
  // Scrambled nets of a smooth f: variance ~ N^-3, far below Monte Carlo's sigma^2 / N.
  EXPECT_LT(var0 / kSeeds, 0.01 * mcVar / kPoints);
}

TEST(SobolListDraws, CoverThePassWithinBudgetNeverStraddlingABlock) {
  for (int iterations : {1, 7, 100, 256, 1000, 4096})
    for (int budget : {1, 16, 256})
      for (int m : {16, 256, 1024})
        for (std::uint32_t pass : {0u, 1u, 5u, 1000u}) {
          const int envPerPass = iterations / 2 + 1;  // mis-like: environment samples first
          const auto draws = render::sobolListDraws(iterations, budget, envPerPass, pass, m);
          int next = 0;
          for (const auto& d : draws) {
            ASSERT_EQ(d.range.first, next);
            ASSERT_GE(d.range.count, 1);
            ASSERT_LE(d.range.count, budget);
            const int envEnd = std::min(d.range.first + d.range.count, envPerPass);
            if (d.range.first < envEnd) {
              const std::uint32_t q0 = pass * envPerPass + d.range.first;
              const std::uint32_t q1 = pass * envPerPass + envEnd - 1;
              ASSERT_EQ(q0 / m, q1 / m) << "draw straddles a block";
              ASSERT_EQ(d.listBase, q0 / m * m);
            }
            next += d.range.count;
          }
          ASSERT_EQ(next, iterations);
        }
}
