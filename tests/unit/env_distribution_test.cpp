// The distribution on the CPU: pdfEnv integrates to one over the sphere (an
// independent lat-long quadrature), each texel's integral is its probability,
// the MIS-compensated table, and the black-map fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "env_test_maps.hpp"
#include "envmap/env_distribution.hpp"
#include "envmap/env_distribution_file.hpp"
#include "envmap/latlong.hpp"

using namespace ibl;

namespace {

// Integral of pdfEnv over the sphere and over each texel, on a W x W/2 lat-long grid of
// sub-samples weighted by their exact solid angle (independent of the cube parametrisation).
std::vector<double> texelIntegrals(const EnvDistribution& dist, int W, double* sphere) {
  const int H = W / 2, F = dist.info.faceSize;
  std::vector<double> perTexel(std::size_t(6) * F * F, 0.0);
  double total = 0;
  for (int y = 0; y < H; ++y) {
    const double omega = (2 * M_PI / W) * (std::cos(M_PI * y / H) - std::cos(M_PI * (y + 1) / H));
    for (int x = 0; x < W; ++x) {
      const glm::dvec3 d = latlong::texelCenterDirection(x, y, W, H);
      const double v = pdfEnv(dist, glm::vec3(d)) * omega;
      total += v;
      const cube::Texel t = cube::texelOf(d, F);
      perTexel[(std::size_t(t.face) * F + t.j) * F + t.i] += v;
    }
  }
  *sphere = total;
  return perTexel;
}

}  // namespace

TEST(EnvDistribution, PdfIntegratesToOneAndToEachTexelsProbability) {
  const EnvDistribution dist = buildEnvDistribution(test::hashedCube(4, 0.05f, 3.0f, 1), "mem", {});
  double sphere = 0;
  const std::vector<double> perTexel = texelIntegrals(dist, 4096, &sphere);
  EXPECT_NEAR(sphere, 1.0, 1e-3);  // midpoint quadrature across texel edges: ~3e-4 at this grid
  const std::vector<double> p = aliasProbabilities(dist.table);
  // Texel edges cut lat-long cells, so each texel's sum carries a few 1e-3 of quadrature error.
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(perTexel[k] / p[k], 1.0, 5e-3) << "texel " << k;
}

TEST(EnvDistribution, CpuSamplePdfIsPdfEnvOfItsDirection) {
  const EnvDistribution dist = buildEnvDistribution(test::hashedCube(8, 0.0f, 1.0f, 2), "mem", {});
  std::size_t mismatched = 0;
  const std::uint32_t n = 20000;
  for (std::uint32_t s = 0; s < n; ++s) {
    const rng::U4 bits = rng::randomBlock({0, 0, s, 5}, 0), pos = rng::randomBlock({0, 0, s, 5}, 1);
    const EnvSample e = sampleEnv(dist, bits, {rng::unitFloat(pos[0]), rng::unitFloat(pos[1])});
    mismatched += std::abs(pdfEnv(dist, e.direction) / e.pdf - 1.0f) > 1e-4f;
    const cube::Texel t = cube::texelOf(glm::dvec3(e.direction), 8);
    mismatched += !(t == cube::Texel{e.face, e.i, e.j});
  }
  EXPECT_LE(mismatched, n / 5000);
}

TEST(EnvDistribution, MisCompensationZeroesTexelsUnderTheMean) {
  const CubeMap cube = test::hashedCube(8, 0.0f, 2.0f, 4);
  const EnvDistribution plain = buildEnvDistribution(cube, "mem", {});
  const EnvDistribution comp = buildEnvDistribution(cube, "mem", {EnvWeighting::Luminance, true, 1});
  ASSERT_TRUE(comp.info.misCompensated);
  const double mean = plain.info.totalPower / (4 * M_PI);
  EXPECT_NEAR(comp.info.compensationMean, mean, 1e-12 * mean);
  EXPECT_EQ(comp.info.totalPower, plain.info.totalPower);
  const std::vector<double> p = aliasProbabilities(comp.table);
  double sum = 0;
  std::size_t zeroed = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const double m = texelMeasure(cube.texel(f, i, j), 3, EnvWeighting::Luminance);
        const std::size_t k = (std::size_t(f) * 8 + j) * 8 + i;
        if (m <= mean) {
          EXPECT_EQ(p[k], 0.0) << "texel " << k << " is under the mean";
          ++zeroed;
        }
        sum += std::max(m - mean, 0.0) * cube::texelSolidAngle(i, j, 8);
      }
  EXPECT_GT(zeroed, 100u);
  EXPECT_NEAR(comp.info.sampledPower, sum, 1e-6 * sum);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const double m = texelMeasure(cube.texel(f, i, j), 3, EnvWeighting::Luminance);
        if (m > mean) {
          EXPECT_NEAR(p[(std::size_t(f) * 8 + j) * 8 + i] * sum / ((m - mean) * cube::texelSolidAngle(i, j, 8)), 1.0,
                      1e-6);
        }
      }
}

TEST(EnvDistribution, CompensatedTableIsForMisOnly) {
  const EnvDistribution comp =
      buildEnvDistribution(test::hashedCube(4, 0.0f, 1.0f, 4), "map.exr", {EnvWeighting::Luminance, true, 1});
  EXPECT_NO_THROW(checkDistributionForMode(comp.info, "c.envcdf", "mis"));
  try {
    checkDistributionForMode(comp.info, "c.envcdf", "env-is");
    FAIL() << "env-is accepted a compensated table";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), "c.envcdf");
    EXPECT_NE(std::string(e.what()).find("--mis-compensation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("envcdf build map.exr -o c.envcdf"), std::string::npos) << e.what();
  }
  const EnvDistribution plain = buildEnvDistribution(test::hashedCube(4, 0.0f, 1.0f, 4), "map.exr", {});
  EXPECT_NO_THROW(checkDistributionForMode(plain.info, "p.envcdf", "env-is"));
  EXPECT_NO_THROW(checkDistributionForMode(plain.info, "p.envcdf", "mis"));
  for (const char* mode : {"uniform", "brdf-is", "convolution", "directional"}) {
    EXPECT_FALSE(modeUsesEnvDistribution(mode)) << mode;
    EXPECT_THROW(checkDistributionForMode(plain.info, "p.envcdf", mode), ToolError) << mode;
  }
}

TEST(EnvDistribution, ConstantMapCompensatedFallsBackToUniform) {
  CubeMap cube(4, 3);
  for (auto& f : cube.faces) f.assign(f.size(), 0.5f);
  const EnvDistribution comp = buildEnvDistribution(cube, "furnace", {EnvWeighting::Luminance, true, 1});
  EXPECT_TRUE(comp.info.uniformFallback());
  EXPECT_GT(comp.info.totalPower, 0.0);
  EXPECT_FLOAT_EQ(pdfEnv(comp, {0.3f, 0.4f, 0.5f}), float(1 / (4 * M_PI)));
}

TEST(EnvDistribution, WeightingsMeasureTheRightChannels) {
  const float t[3] = {1.0f, 4.0f, 2.0f};
  EXPECT_DOUBLE_EQ(texelMeasure(t, 3, EnvWeighting::Luminance), 0.2126 + 0.7152 * 4 + 0.0722 * 2);
  EXPECT_DOUBLE_EQ(texelMeasure(t, 3, EnvWeighting::Average), 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(texelMeasure(t, 3, EnvWeighting::Max), 4.0);
  EXPECT_DOUBLE_EQ(texelMeasure(t, 1, EnvWeighting::Max), 1.0);
}

// The parallel passes sum over fixed blocks (65536 cells), so the table is the same
// bit for bit whatever the thread count; F = 120 gives 86400 cells, two blocks.
TEST(EnvDistribution, TableDoesNotDependOnThreadCount) {
  const CubeMap cube = test::sunCube(120, 3, 0.5f, 1e6f, 2, 7, 90);
  const EnvDistribution one = buildEnvDistribution(cube, "m", {EnvWeighting::Luminance, false, 1});
  for (int threads : {2, 3, 7}) {
    const EnvDistribution many = buildEnvDistribution(cube, "m", {EnvWeighting::Luminance, false, threads});
    ASSERT_EQ(many.table.size(), one.table.size());
    EXPECT_EQ(std::memcmp(many.table.data(), one.table.data(), one.table.size() * sizeof(AliasCell)), 0) << threads;
    EXPECT_EQ(many.info.sampledPower, one.info.sampledPower) << threads;
    EXPECT_EQ(many.info.sourceHash, one.info.sourceHash) << threads;
  }
}
