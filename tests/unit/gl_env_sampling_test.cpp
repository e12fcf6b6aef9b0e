// Env sampling on the GL driver (shaders/env/env_sampling.glsl) against the
// table and against its CPU twin: texel histogram (chi-square), pdf
// consistency, and Monte Carlo integrals of 1/pdf and L/pdf.
#include <gtest/gtest.h>

#include <cmath>

#include "env_test_maps.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

constexpr std::uint32_t kSamples = 1u << 19;

std::size_t texelIndex(const EnvSample& s, int F) {
  return (std::size_t(s.face) * F + s.j) * F + s.i;
}

// Pearson's chi-square over cells with expected count >= 5 (the rest pooled); fails
// beyond df + 6 sqrt(2 df), about 6 standard deviations.
void expectChiSquareFits(const std::vector<double>& expected, const std::vector<double>& observed) {
  double chi2 = 0, pooledE = 0, pooledO = 0;
  int df = -1;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    if (expected[k] == 0) {
      EXPECT_EQ(observed[k], 0) << "cell " << k << " has probability 0 but was sampled";
      continue;
    }
    if (expected[k] < 5) {
      pooledE += expected[k], pooledO += observed[k];
      continue;
    }
    chi2 += (observed[k] - expected[k]) * (observed[k] - expected[k]) / expected[k];
    ++df;
  }
  if (pooledE > 0) chi2 += (pooledO - pooledE) * (pooledO - pooledE) / pooledE, ++df;
  ASSERT_GT(df, 10);
  EXPECT_LT(chi2, df + 6.0 * std::sqrt(2.0 * df)) << "chi-square " << chi2 << " with " << df << " degrees of freedom";
}

struct Moments {
  double mean = 0, stderr_ = 0;
};
template <class F>
Moments monteCarlo(const std::vector<gl::GpuEnvSample>& samples, F&& f) {
  double sum = 0, sum2 = 0;
  for (const auto& g : samples) {
    const double v = f(g.sample);
    sum += v, sum2 += v * v;
  }
  const double n = double(samples.size()), mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

// A map with texels over four orders of magnitude and a sun.
CubeMap testMap(int F) {
  CubeMap cube = test::hashedCube(F, 0.0f, 1.0f, 3);
  for (auto& face : cube.faces)
    for (float& v : face) v = 0.01f + v * v * v * v;
  float* sun = cube.texel(2, F / 3, F / 2);
  for (int c = 0; c < 3; ++c) sun[c] = 500.0f;
  return cube;
}

}  // namespace

TEST(GlEnvSampling, GpuMatchesTheCpuTwin) {
  test::glContext();
  // 600 faces: 2.16M texels, so the 64-bit index draw (umulExtended) matters.
  for (int F : {16, 600}) {
    SCOPED_TRACE("face size " + std::to_string(F));
    const EnvDistribution dist = buildEnvDistribution(testMap(F), "mem", {});
    const auto gpu = gl::drawEnvSamples(dist, 1u << 16, 42);
    std::size_t farOff = 0;
    for (std::uint32_t s = 0; s < gpu.size(); ++s) {
      const EnvSample c = gl::sampleEnvCpu(dist, s, 42);
      const EnvSample& g = gpu[s].sample;
      ASSERT_EQ(g.face, c.face) << "sample " << s;
      ASSERT_EQ(g.i, c.i) << "sample " << s;
      ASSERT_EQ(g.j, c.j) << "sample " << s;
      farOff += glm::length(g.direction - c.direction) > 1e-5f || std::abs(g.pdf / c.pdf - 1.0f) > 1e-5f;
    }
    EXPECT_EQ(farOff, 0u);
  }
}

TEST(GlEnvSampling, TexelHistogramFitsTheTable) {
  test::glContext();
  const int F = 12;
  const EnvDistribution dist = buildEnvDistribution(testMap(F), "mem", {});
  const auto samples = gl::drawEnvSamples(dist, kSamples, 7);
  std::vector<double> expected(dist.table.size()), observed(dist.table.size(), 0);
  const std::vector<double> p = aliasProbabilities(dist.table);
  for (std::size_t k = 0; k < p.size(); ++k) expected[k] = p[k] * kSamples;
  for (const auto& g : samples) observed[texelIndex(g.sample, F)] += 1;
  expectChiSquareFits(expected, observed);
}

TEST(GlEnvSampling, PdfEnvOfEachSampleEqualsItsPdf) {
  test::glContext();
  const EnvDistribution dist = buildEnvDistribution(testMap(16), "mem", {});
  const auto samples = gl::drawEnvSamples(dist, kSamples, 9);
  // A direction rounded onto a texel edge may read the neighbour's pdf: allow 1 in 10^4.
  std::size_t mismatched = 0;
  for (const auto& g : samples) {
    ASSERT_GT(g.sample.pdf, 0.0f);
    mismatched += std::abs(g.pdfEnvOfDirection / g.sample.pdf - 1.0f) > 1e-4f;
    EXPECT_NEAR(glm::length(g.sample.direction), 1.0f, 1e-6f);
  }
  EXPECT_LE(mismatched, kSamples / 10000);
}

TEST(GlEnvSampling, MonteCarloEstimatesFourPiAndThePower) {
  test::glContext();
  const int F = 16;
  const CubeMap cube = testMap(F);
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  const auto samples = gl::drawEnvSamples(dist, kSamples, 11);
  const Moments area = monteCarlo(samples, [](const EnvSample& s) { return 1.0 / s.pdf; });
  EXPECT_NEAR(area.mean, 4.0 * M_PI, 5.0 * area.stderr_ + 1e-6);
  EXPECT_LT(area.stderr_, 0.05 * 4.0 * M_PI) << "the test would not notice a wrong pdf";
  const Moments power = monteCarlo(samples, [&](const EnvSample& s) {
    return texelMeasure(cube.texel(s.face, s.i, s.j), 3, EnvWeighting::Luminance) / s.pdf;
  });
  EXPECT_NEAR(power.mean, dist.info.totalPower, 5.0 * power.stderr_ + 1e-9 * dist.info.totalPower);
  EXPECT_LT(power.stderr_, 0.01 * dist.info.totalPower);
}

// Inside a texel the density follows the face-plane Jacobian: on a 1x1-face cube of one
// colour every face has probability 1/6 and samples are uniform over the face square.
TEST(GlEnvSampling, InsideATexelSamplesAreUniformOnTheFacePlane) {
  test::glContext();
  CubeMap cube(1, 3);
  for (auto& f : cube.faces) f.assign(3, 2.0f);
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  const auto samples = gl::drawEnvSamples(dist, kSamples, 5);
  const int G = 8;  // G x G cells of each face square
  std::vector<double> observed(6 * G * G, 0), expected(6 * G * G, kSamples / (6.0 * G * G));
  std::size_t wrongPdf = 0;
  for (const auto& g : samples) {
    const cube::FaceCoord fc = cube::faceCoordOf(glm::dvec3(g.sample.direction));
    const int x = std::min(G - 1, int((fc.a + 1) * 0.5 * G)), y = std::min(G - 1, int((fc.b + 1) * 0.5 * G));
    observed[(fc.face * G + y) * G + x] += 1;
    // pdf = (1/6) * (F^2 / 4) * (1 + a^2 + b^2)^(3/2), F = 1
    const double r2 = 1 + fc.a * fc.a + fc.b * fc.b;
    wrongPdf += std::abs(g.sample.pdf - (1.0 / 6.0) * 0.25 * r2 * std::sqrt(r2)) > 1e-5;
  }
  EXPECT_EQ(wrongPdf, 0u);
  expectChiSquareFits(expected, observed);
}

TEST(GlEnvSampling, BlackMapFallsBackToUniformDirections) {
  test::glContext();
  const CubeMap black(8, 3);
  const EnvDistribution dist = buildEnvDistribution(black, "black", {});
  ASSERT_TRUE(dist.info.uniformFallback());
  EXPECT_EQ(dist.info.totalPower, 0.0);
  EXPECT_TRUE(dist.table.empty());
  const auto samples = gl::drawEnvSamples(dist, kSamples, 3);
  const float uniform = float(1.0 / (4.0 * M_PI));
  glm::dvec3 mean(0.0);
  std::vector<double> observed(6, 0), expected(6, kSamples / 6.0);
  for (const auto& g : samples) {
    ASSERT_FLOAT_EQ(g.sample.pdf, uniform);
    ASSERT_FLOAT_EQ(g.pdfEnvOfDirection, uniform);
    mean += glm::dvec3(g.sample.direction);
    observed[g.sample.face] += 1;
  }
  mean /= double(kSamples);
  // Uniform on the sphere: each coordinate has variance 1/3.
  const double tol = 6.0 * std::sqrt(1.0 / 3.0 / kSamples);
  EXPECT_NEAR(mean.x, 0, tol);
  EXPECT_NEAR(mean.y, 0, tol);
  EXPECT_NEAR(mean.z, 0, tol);
  for (int f = 0; f < 6; ++f) EXPECT_NEAR(observed[f], expected[f], 6.0 * std::sqrt(expected[f])) << "face " << f;
}

TEST(GlEnvSampling, MapBrightInOneFaceOnlySamplesThatFace) {
  test::glContext();
  const int F = 8;
  CubeMap cube(F, 3);
  for (float& v : cube.faces[3]) v = 1.0f;  // -Y only
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  const auto samples = gl::drawEnvSamples(dist, 1u << 16, 13);
  for (const auto& g : samples) ASSERT_EQ(g.sample.face, 3);
  EXPECT_EQ(pdfEnv(dist, {0.0f, 1.0f, 0.0f}), 0.0f);  // +Y: no light, no density
  EXPECT_GT(pdfEnv(dist, {0.0f, -1.0f, 0.0f}), 0.0f);
  const Moments area = monteCarlo(samples, [](const EnvSample& s) { return 1.0 / s.pdf; });
  EXPECT_NEAR(area.mean, 4.0 * M_PI / 6.0, 5.0 * area.stderr_ + 1e-6);  // the support is one face
}
