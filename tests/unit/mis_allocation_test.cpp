// --mis-env-fraction: parsing, the per-pass counts, the probe's settings and its
// choice (libcommon/render/montecarlo/mis_allocation), on the CPU.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/montecarlo/mis_allocation.hpp"
#include "render/montecarlo/mis_probe.hpp"
#include "render/render_settings.hpp"

namespace r = ibl::render;

TEST(MisAllocation, ParsesFractionsAndAuto) {
  r::RenderSettings s;
  r::parseMisEnvFraction("0.25", s);
  EXPECT_EQ(s.misEnvFraction, 0.25);
  EXPECT_EQ(s.misAllocation, ibl::render::MisAllocation::Fixed);
  r::parseMisEnvFraction("auto", s);
  EXPECT_EQ(s.misAllocation, ibl::render::MisAllocation::Image);
  r::parseMisEnvFraction("1", s);
  EXPECT_EQ(s.misAllocation, ibl::render::MisAllocation::Fixed);
  for (const char* bad : {"", "1.5", "-0.1", "nan", "half", "0.5x", "inf"})
    EXPECT_THROW(r::parseMisEnvFraction(bad, s), ibl::ToolError) << bad;
}

TEST(MisAllocation, EnvSamplesAreTheCeilingOfFTimesN) {
  r::RenderSettings s;
  const struct {
    double f;
    int n, env;
  } cases[] = {{0.5, 3, 2},  {0.5, 1, 1}, {0.5, 64, 32}, {0.25, 4, 1},      {0.25, 5, 2},       {0.875, 8, 7},
               {0.1, 10, 1}, {0.0, 7, 0}, {1.0, 7, 7},   {1.0 / 16, 32, 2}, {15.0 / 16, 32, 30}};
  for (const auto& c : cases) {
    s.misEnvFraction = c.f;
    s.samples = c.n;
    EXPECT_EQ(r::misEnvSamples(s, false), c.env) << c.f << " of " << c.n;
  }
}

TEST(MisAllocation, ACompensatedTableKeepsABrdfSampleInEveryPass) {
  // Its texels under the mean have probability 0: a pass without a BRDF sample misses them.
  r::RenderSettings s;
  const struct {
    double f;
    int n, env;
  } cases[] = {{15.0 / 16, 8, 7}, {0.9, 2, 1}, {0.5, 3, 2}, {0.5, 2, 1}, {0.0, 1, 0}, {15.0 / 16, 32, 30}};
  for (const auto& c : cases) {
    s.misEnvFraction = c.f;
    s.samples = c.n;
    EXPECT_EQ(r::misEnvSamples(s, true), c.env) << c.f << " of " << c.n;
    EXPECT_NO_THROW(r::checkMisAllocation(s, true)) << c.f << " of " << c.n;
  }
  // Refused: every sample of a pass from the table.
  s.samples = 8;
  s.misEnvFraction = 1;
  EXPECT_THROW(r::checkMisAllocation(s, true), ibl::ToolError);
  s.misSampling = r::MisSampling::OneSample;
  EXPECT_THROW(r::checkMisAllocation(s, true), ibl::ToolError);
  s.misEnvFraction = 15.0 / 16;
  s.samples = 1;
  EXPECT_NO_THROW(r::checkMisAllocation(s, true));  // one-sample: a BRDF sample with probability 1/16
  s.misSampling = r::MisSampling::TwoSample;
  EXPECT_THROW(r::checkMisAllocation(s, true), ibl::ToolError);
  s.misAllocation = ibl::render::MisAllocation::Image;
  EXPECT_THROW(r::checkMisAllocation(s, true), ibl::ToolError);
  // Uncompensated tables and other modes are left alone.
  EXPECT_NO_THROW(r::checkMisAllocation(s, false));
  s.mode = r::Mode::EnvIs;
  EXPECT_NO_THROW(r::checkMisAllocation(s, true));
}

TEST(MisAllocation, ProbeIsSmallTwoSampleAndOnItsOwnSeed) {
  r::RenderSettings s;
  s.width = 1024;
  s.height = 256;
  s.samples = 7;
  s.passes = 9;
  s.misSampling = r::MisSampling::OneSample;
  s.misAllocation = ibl::render::MisAllocation::Image;
  const r::RenderSettings p = r::misProbeSettings(s);
  EXPECT_EQ(p.width, 64);
  EXPECT_EQ(p.height, 16);
  EXPECT_EQ(p.passes, 1);
  EXPECT_EQ(p.misSampling, r::MisSampling::TwoSample);
  EXPECT_EQ(p.misAllocation, ibl::render::MisAllocation::Fixed);
  EXPECT_NE(p.seed, s.seed);
  // Two samples of each technique per pixel at the extreme fractions: both variances are estimated.
  for (double f : r::misProbeFractions()) {
    r::RenderSettings q = p;
    q.misEnvFraction = f;
    EXPECT_GE(r::misEnvSamples(q, false), 2) << f;
    EXPECT_GE(q.samples - r::misEnvSamples(q, false), 2) << f;
  }
  s.width = s.height = 16;  // small images stay as they are
  EXPECT_EQ(r::misProbeSettings(s).width, 16);
}

TEST(MisAllocation, ChoosesTheLeastVarianceTiesTowardOneHalfAndSkipsNan) {
  const auto& f = r::misProbeFractions();
  const r::MisSampleCost equal{1, 1};
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(r::chooseMisEnvFraction({5, 4, 3, 2, 1, 0.5, 0.7}, equal).fraction, f[5]);
  EXPECT_EQ(r::chooseMisEnvFraction({0.1, 4, 3, 2, 1, 0.5, 0.7}, equal).fraction, f[0]);
  EXPECT_EQ(r::chooseMisEnvFraction({1, 1, 1, 1, 1, 1, 1}, equal).fraction, 0.5);
  EXPECT_EQ(r::chooseMisEnvFraction({1, 1, 2, 3, 2, 1, 1}, equal).fraction, 0.125);  // 1/8 and 7/8 tie: 1/8 first
  EXPECT_EQ(r::chooseMisEnvFraction({NAN, 3, 3, 3, 3, 3, INFINITY}, equal).fraction, 0.5);
  const r::MisChoice c = r::chooseMisEnvFraction({1, 2, 3, 4, 5, 6, 7}, equal);
  EXPECT_EQ(c.report(), "0.0625:1 0.125:2 0.25:3 0.5:4 0.75:5 0.875:6 0.9375:7");
  EXPECT_THROW(r::chooseMisEnvFraction({1, 2}, equal), ibl::ToolError);
}

TEST(MisAllocation, WeighsVarianceByTheCostModel) {
  // Variances that favour F = 1/4 at equal cost; a BRDF sample 3x an environment
  // sample's cost moves the optimum to F = 1/2: 2 x 2 = 4 < 1.8 x 2.5 = 4.5 at 1/4.
  const std::vector<double> v{3, 2.5, 1.8, 2, 3.2, 4, 4.5};
  EXPECT_EQ(r::chooseMisEnvFraction(v, {1, 1}).fraction, 0.25);
  EXPECT_EQ(r::chooseMisEnvFraction(v, {1, 3}).fraction, 0.5);
  // Costlier environment samples push toward the BRDF.
  EXPECT_EQ(r::chooseMisEnvFraction({1.2, 1.1, 1, 1.05, 1.3, 1.4, 1.5}, {5, 1}).fraction, 0.0625);
  EXPECT_DOUBLE_EQ(r::kMisSampleCost.at(0.25), 0.25 * r::kMisSampleCost.env + 0.75 * r::kMisSampleCost.brdf);
  EXPECT_EQ(r::kMisSampleCost.report(), "env=1 brdf=3 env-is=1 brdf-is=3");
}

TEST(MisCostModel, ParsesOneCostOrEachProgramsAndRefusesTheRest) {
  const r::MisSampleCost one = r::parseMisCost("1.5");
  EXPECT_EQ(one.brdf, 1.5);
  EXPECT_EQ(one.brdfProgram, 1.5);  // each program costs its mis end
  EXPECT_EQ(one.envProgram, 1.0);
  const r::MisSampleCost all = r::parseMisCost("brdf-is=1.2,brdf=2,env-is=0.9");
  EXPECT_EQ(all.brdf, 2.0);
  EXPECT_EQ(all.envProgram, 0.9);
  EXPECT_EQ(all.brdfProgram, 1.2);
  EXPECT_EQ(r::parseMisCost("brdf=2").brdfProgram, 2.0);
  for (const char* bad : {"", "0", "101", "nan", "inf", "brdf-is=1", "brdf=2,", "brdf=2,,env-is=1", "brdf=2,x=1",
                          "brdf=2 env-is=1", "brdf=", "=2"})
    EXPECT_THROW(r::parseMisCost(bad), ibl::ToolError) << bad;
}

TEST(MisCostModel, TheStoredModelFollowsTheDriver) {
  // calibration/mis-cost.txt: llvmpipe's measured line, then "*" for any other driver.
  const r::MisCostModel llvmpipe = r::storedMisCost("llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_NE(llvmpipe.source.find("llvmpipe"), std::string::npos) << llvmpipe.source;
  const r::MisCostModel other = r::storedMisCost("NVIDIA H100 80GB HBM3/PCIe/SSE2");
  EXPECT_NE(other.source.find(": *"), std::string::npos) << other.source;
  EXPECT_EQ(other.cost.brdf, 3.0);
}

TEST(MisAllocation, RelativeVarianceOfTheProbeImage) {
  // One object pixel with 4 env samples (values 1, 3, 1, 3) and 4 BRDF samples (all 2),
  // and one background pixel: mean 2, variance of the mean 4 * (4/3) / 64 per channel.
  r::Accumulation a;
  a.sum = ibl::Image(2, 1, 4);
  a.moments = ibl::Image(2, 1, 4);
  a.envSum = ibl::Image(2, 1, 4);
  a.brdfSquares = ibl::Image(2, 1, 4);
  a.background = ibl::Image(2, 1, 4);
  for (int c = 0; c < 3; ++c) {
    a.sum.at(0, 0, c) = 16;
    a.moments.at(0, 0, c) = 20;
    a.envSum.at(0, 0, c) = 8;
    a.brdfSquares.at(0, 0, c) = 16;
  }
  a.sum.at(0, 0, 3) = 8;
  a.envSum.at(0, 0, 3) = 4;
  EXPECT_NEAR(r::misProbeRelativeVariance(a), (4.0 * 4.0 / 3.0 / 64.0) / (4.0 + 0.01), 1e-9);
}

TEST(MisAllocation, PerPixelProbeScaleGrowsWithTheRenderPast64Squared) {
  const auto scale = [](int w, int h) {
    r::RenderSettings s;
    s.width = w;
    s.height = h;
    return r::misProbeScale(s);
  };
  EXPECT_EQ(scale(62, 64), 1);  // under 64: full size
  EXPECT_EQ(scale(65, 64), 1);  // an odd side: full size
  EXPECT_EQ(scale(64, 64), 2);
  EXPECT_EQ(scale(64, 66), 2);    // past 64 x 64, but 4 does not divide 66
  EXPECT_EQ(scale(128, 128), 4);  // 32 x 32 probe pixels
  EXPECT_EQ(scale(256, 256), 4);  // 64 x 64
  EXPECT_EQ(scale(512, 256), 8);  // 64 x 32
  EXPECT_EQ(scale(1024, 1024), 16);
  EXPECT_EQ(scale(202, 202), 2);  // 4 does not divide 202: 101 x 101
  r::RenderSettings s;
  s.width = 1024;
  s.height = 512;
  const r::RenderSettings p = r::misPixelProbeSettings(s, 0);
  EXPECT_EQ(p.width * r::misProbeScale(s), 1024);
  EXPECT_EQ(p.width, 64);
  EXPECT_EQ(p.height, 32);
}
