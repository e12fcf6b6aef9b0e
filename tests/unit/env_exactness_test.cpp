// The probability every texel receives under the stored alias table (enumerated
// from its integers, not sampled) against the target weights m * Omega.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "env_test_maps.hpp"
#include "envmap/alias_table.hpp"
#include "envmap/env_distribution.hpp"
#include "envmap/environment_cube_input.hpp"

using namespace ibl;

namespace {

// Largest relative error over texels; zero-weight texels must get exactly zero.
// The table's unit is 2^-64 of a cell (alias_table.hpp): every texel is within one
// unit, and texels above 1e-16 of the mean weight (>= 1800 units) within 1e-3.
double worstRelativeError(const CubeMap& cube, const EnvDistribution& dist) {
  const auto w = texelWeights(cube, {dist.info.weighting, dist.info.misCompensated, 2});
  const std::vector<double> p = aliasProbabilities(dist.table);
  double total = 0;
  for (float v : w) total += v;
  double worst = 0;
  std::size_t zeroMissed = 0, unitMissed = 0, storedMissed = 0;
  // The largest cell takes the rounding of all the others (alias_table.cpp), so it is checked relatively only.
  const std::size_t largest = std::max_element(w.begin(), w.end()) - w.begin();
  for (std::size_t k = 0; k < w.size(); ++k) {
    // The float each cell stores for pdfs is the enumerated probability, rounded.
    storedMissed += std::abs(double(dist.table[k].probability) - p[k]) > 1e-7 * p[k];
    if (w[k] == 0) {
      zeroMissed += p[k] != 0.0;
      continue;
    }
    // One unit of the table plus the double rounding of the target itself.
    const double target = w[k] / total, n = double(w.size());
    unitMissed += k != largest && std::abs(p[k] - target) * n > std::ldexp(1.0, -64) + 1e-15 * target * n;
    if (target * n > 1e-16) worst = std::max(worst, std::abs(p[k] / target - 1.0));
  }
  EXPECT_EQ(zeroMissed, 0u) << "texels without weight that the table still samples";
  EXPECT_EQ(storedMissed, 0u) << "stored probabilities that are not the table's";
  EXPECT_EQ(unitMissed, 0u) << "texels off their share by more than one 2^-64 unit";
  return worst;
}

}  // namespace

TEST(AliasTable, HandComputedProbabilities) {
  const AliasCells t = buildAliasTable(std::vector<float>{1, 2, 3, 4, 0});
  const std::vector<double> p = aliasProbabilities(t);
  const double expected[] = {0.1, 0.2, 0.3, 0.4, 0.0};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(p[k], expected[k], 1e-15) << k;
  EXPECT_EQ(p[4], 0.0);
  for (int k = 0; k < 5; ++k) EXPECT_FLOAT_EQ(t[k].probability, static_cast<float>(expected[k]));
}

TEST(AliasTable, IndexDrawIsExactFloorOverTheWholeRange) {
  const std::uint32_t n = 6u * 2048u * 2048u;
  EXPECT_EQ(aliasIndex(0, 0, n), 0u);
  EXPECT_EQ(aliasIndex(0xFFFFFFFFu, 0xFFFFFFFFu, n), n - 1);
  // Cell k starts at ceil(k * 2^64 / n): the draw just below goes to k - 1.
  for (std::uint32_t k : {1u, 12345u, n / 2, n - 1}) {
    const unsigned __int128 start = ((static_cast<unsigned __int128>(k) << 64) + n - 1) / n;
    const auto hi = static_cast<std::uint32_t>(start >> 32), lo = static_cast<std::uint32_t>(start);
    EXPECT_EQ(aliasIndex(hi, lo, n), k);
    const unsigned __int128 before = start - 1;
    EXPECT_EQ(aliasIndex(static_cast<std::uint32_t>(before >> 32), static_cast<std::uint32_t>(before), n), k - 1);
  }
}

TEST(AliasTable, CoinKeepsBelowThresholdOnly) {
  const AliasCells t = buildAliasTable(std::vector<float>{1, 3});  // q0 = 0.5: T = 2^63
  ASSERT_EQ(t[0].alias, 1u);
  EXPECT_EQ(aliasSelect(t, 0, 0x7FFFFFFFu, 0xFFFFFFFFu), 0u);
  EXPECT_EQ(aliasSelect(t, 0, 0x80000000u, 0u), 1u);
  EXPECT_EQ(aliasSelect(t, 1, 0xFFFFFFFFu, 0xFFFFFFFFu), 1u);
}

TEST(EnvExactness, OneByOneFaceCube) {
  CubeMap cube(1, 3);
  const float values[6] = {1, 2, 0, 4, 8, 16};
  for (int f = 0; f < 6; ++f)
    for (int c = 0; c < 3; ++c) cube.faces[f][c] = values[f];
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  const std::vector<double> p = aliasProbabilities(dist.table);
  for (int f = 0; f < 6; ++f) EXPECT_NEAR(p[f], values[f] / 31.0, 1e-15) << "face " << f;
  // Six equal solid angles of 4 pi / 6: the power is the mean value times 4 pi / 6.
  EXPECT_NEAR(dist.info.totalPower, 31.0 * 4.0 * M_PI / 6.0, 1e-12);
  EXPECT_LT(worstRelativeError(cube, dist), 1e-12);
}

TEST(EnvExactness, SingleTexelMap) {
  const EnvironmentCube env =
      readEnvironmentCube(std::filesystem::path(BRDFIBL_SOURCE_DIR) / "envmaps/single-texel.exr", 0, false, 2);
  const EnvDistribution dist = buildEnvDistribution(env.cube, "single-texel", {});
  EXPECT_LT(worstRelativeError(env.cube, dist), 1e-12);
}

TEST(EnvExactness, RealHdri) {
  const std::filesystem::path map = "/usr/share/blender/datafiles/studiolights/world/sunset.exr";
  if (!std::filesystem::exists(map)) GTEST_SKIP() << "blender-data is not installed";
  const EnvironmentCube env = readEnvironmentCube(map, 0, true, 2);
  for (EnvWeighting w : {EnvWeighting::Luminance, EnvWeighting::Max}) {
    const EnvDistribution dist = buildEnvDistribution(env.cube, map.string(), {w, false, 2});
    EXPECT_LT(worstRelativeError(env.cube, dist), 1e-10) << weightingName(w);
  }
}

// 2048 faces (an 8k lat-long map) with one texel 1e8 times the rest.
TEST(EnvExactness, Sun1e8At2048Faces) {
  const int F = 2048;
  const CubeMap cube = test::sunCube(F, 1, 1.0f, 1e8f, 4, 1000, 1001);
  const EnvDistribution dist = buildEnvDistribution(cube, "sun", {EnvWeighting::Luminance, false, 2});
  const auto w = texelWeights(cube, {EnvWeighting::Luminance, false, 2});
  double total = 0;
  for (float v : w) total += v;

  // The trap the table avoids: a float CDF over these weights gives many texels zero width.
  std::size_t zeroWidth = 0;
  float cdf = 0;
  for (double v : w) {
    const float next = cdf + static_cast<float>(v / total);
    zeroWidth += next == cdf;
    cdf = next;
  }
  EXPECT_GT(zeroWidth, w.size() / 4) << "a float CDF would have been fine here; the test map is too easy";

  const std::vector<double> p = aliasProbabilities(dist.table);
  double worst = 0;
  std::size_t worstAt = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double rel = std::abs(p[k] / (w[k] / total) - 1.0);
    if (rel > worst) worst = rel, worstAt = k;
  }
  EXPECT_LT(worst, 1e-3) << "texel " << worstAt;
  EXPECT_LT(worst, 1e-12) << "texel " << worstAt << " (integer construction: near double precision)";
  // The stored float probabilities (what the pdf uses) are the enumerated ones, rounded.
  for (std::size_t k : {std::size_t(0), worstAt, (4 * std::size_t(F) + 1001) * F + 1000, w.size() - 1})
    EXPECT_NEAR(dist.table[k].probability / p[k], 1.0, 1e-7);
}
