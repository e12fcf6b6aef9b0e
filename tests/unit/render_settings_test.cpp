// brdf-render's pure parts: option parsing, the environment rotation, the seed's
// aliases, the sRGB encoding and the accumulation's resolve.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/accumulation.hpp"
#include "render/env_rotation.hpp"
#include "render/render_settings.hpp"
#include "render/session/legacy_arguments.hpp"
#include "render/session/progress_bar.hpp"
#include "render/session/render_output.hpp"

namespace r = ibl::render;

TEST(RenderSettings, ParsesResolutions) {
  int w = 0, h = 0;
  r::parseResolution("64", w, h);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 64);
  r::parseResolution("320x200", w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 200);
  for (const char* bad : {"", "0", "-4", "12x", "x12", "3x0", "4.5", "10x10x2"})
    EXPECT_THROW(r::parseResolution(bad, w, h), ibl::ToolError) << bad;
}

TEST(RenderSettings, ModesRoundTripAndUnknownIsAnError) {
  for (const auto& name : r::modeNames()) EXPECT_EQ(r::modeName(r::parseMode(name)), name);
  EXPECT_THROW(r::parseMode("convolve"), ibl::ToolError);
  EXPECT_EQ(r::parseMode("convolution"), r::Mode::Convolution);
  EXPECT_EQ(r::modeShaderFile(r::Mode::EnvIs), "render/env-is.frag");
}

TEST(RenderSettings, RefusesEmptySampleCountsAndBadLights) {
  r::RenderSettings s;
  s.samples = 0;
  EXPECT_THROW(r::validate(s), ibl::ToolError);
  s.samples = 3;
  s.mode = r::Mode::Mis;
  EXPECT_NO_THROW(r::validate(s));  // odd two-sample mis: ceil/floor allocation
  s.lightIrradiance = -1;
  EXPECT_THROW(r::validate(s), ibl::ToolError);
  s.lightIrradiance = 2;
  s.lightDirection = {0, 0, 0};
  EXPECT_THROW(r::validate(s), ibl::ToolError);
  s.lightDirection = {0, 0, 1};
  const auto d = r::parseDirection("--light-dir", "1,-2.5,3e-1");
  EXPECT_EQ(d[0], 1);
  EXPECT_EQ(d[1], -2.5);
  EXPECT_EQ(d[2], 0.3);
  for (const char* bad : {"", "1,2", "1,2,3,4", "a,b,c", "0,0,0", "1,nan,0", "1,,2"})
    EXPECT_THROW(r::parseDirection("--light-dir", bad), ibl::ToolError) << bad;
  s.passes = -1;
  EXPECT_THROW(r::validate(s), ibl::ToolError);
}

TEST(EnvRotation, IsRxThetaTimesRyPhi) {
  // Ry(90) takes +Z to +X; Rx(90) takes +Y to +Z.
  const glm::dvec3 a = r::envToWorld(0, 90) * glm::dvec3(0, 0, 1);
  EXPECT_NEAR(glm::length(a - glm::dvec3(1, 0, 0)), 0, 1e-12);
  const glm::dvec3 b = r::envToWorld(90, 0) * glm::dvec3(0, 1, 0);
  EXPECT_NEAR(glm::length(b - glm::dvec3(0, 0, 1)), 0, 1e-12);
  // The order: phi first, then theta. Ry(90) +Z = +X, and Rx leaves +X alone.
  const glm::dvec3 c = r::envToWorld(90, 90) * glm::dvec3(0, 0, 1);
  EXPECT_NEAR(glm::length(c - glm::dvec3(1, 0, 0)), 0, 1e-12);
  // Ry(90) +X = -Z, then Rx(90) -Z = +Y.
  const glm::dvec3 d = r::envToWorld(90, 90) * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(glm::length(d - glm::dvec3(0, 1, 0)), 0, 1e-12);
}

TEST(LegacyArguments, SingleDashNamesBecomeLongOptions) {
  const char* argv[] = {"brdf-render", "-rendering", "mis", "-ibl=x.exr", "-samples", "4", "a.brdf", "--", "-phi"};
  std::vector<char*> args;
  for (const char* a : argv) args.push_back(const_cast<char*>(a));
  const auto out = r::rewriteLegacyArguments(static_cast<int>(args.size()), args.data());
  const std::vector<std::string> expected{"brdf-render", "--mode", "mis", "--ibl=x.exr", "--samples",
                                          "4",           "a.brdf", "--",  "-phi"};
  EXPECT_EQ(out, expected);
}

TEST(RenderOutput, SrgbEncodingAndExportNames) {
  EXPECT_FLOAT_EQ(r::srgbEncode(0), 0);
  EXPECT_FLOAT_EQ(r::srgbEncode(1), 1);
  EXPECT_FLOAT_EQ(r::srgbEncode(2), 1);
  EXPECT_FLOAT_EQ(r::srgbEncode(-1), 0);
  EXPECT_NEAR(r::srgbEncode(0.18f), 0.4613561f, 1e-6);
  EXPECT_EQ(r::exportFiles("out/x").size(), 2u);
  EXPECT_EQ(r::exportFiles("x.png").size(), 1u);
  EXPECT_THROW(r::exportFiles("x.jpg"), ibl::ToolError);
}

TEST(Accumulation, MeanVarianceBackgroundAndNanCount) {
  r::Accumulation a;
  a.sum = ibl::Image(2, 1, 4);
  a.moments = ibl::Image(2, 1, 4);
  a.background = ibl::Image(2, 1, 4);
  // Pixel 0: samples 1, 1, 3, 3: mean 2, sample variance 4/3, variance of the mean 1/3.
  for (int c = 0; c < 3; ++c) {
    a.sum.at(0, 0, c) = 8;
    a.moments.at(0, 0, c) = 20;
    a.background.at(1, 0, c) = 0.5f;
  }
  a.sum.at(0, 0, 3) = 4;
  a.moments.at(0, 0, 3) = 3;  // NaN count
  const r::Resolved env = r::resolve(a, r::Background::Env);
  EXPECT_FLOAT_EQ(env.colour.at(0, 0, 0), 2);
  EXPECT_FLOAT_EQ(env.variance.at(0, 0, 1), 1.0f / 3);
  EXPECT_FLOAT_EQ(env.colour.at(1, 0, 2), 0.5f);
  EXPECT_FLOAT_EQ(env.colour.at(1, 0, 3), 1);
  EXPECT_EQ(env.nanCount, 3u);
  EXPECT_EQ(env.objectPixels, 1u);
  const r::Resolved clear = r::resolve(a, r::Background::Transparent);
  EXPECT_FLOAT_EQ(clear.colour.at(1, 0, 0), 0);
  EXPECT_FLOAT_EQ(clear.colour.at(1, 0, 3), 0);
}

TEST(Accumulation, TwoKindsOfSamplesAddTheirOwnVariances) {
  // Three env samples 1, 2, 3 (variance 1) and two BRDF samples 0, 4 (variance 8):
  // mean 2, variance of the mean (3 * 1 + 2 * 8) / 25.
  r::Accumulation a;
  a.sum = ibl::Image(1, 1, 4);
  a.moments = ibl::Image(1, 1, 4);
  a.background = ibl::Image(1, 1, 4);
  a.envSum = ibl::Image(1, 1, 4);
  a.brdfSquares = ibl::Image(1, 1, 4);
  a.sum.at(0, 0, 0) = 10;
  a.sum.at(0, 0, 3) = 5;
  a.moments.at(0, 0, 0) = 14;
  a.envSum.at(0, 0, 0) = 6;
  a.envSum.at(0, 0, 3) = 3;
  a.brdfSquares.at(0, 0, 0) = 16;
  const r::Resolved out = r::resolve(a, r::Background::Black);
  EXPECT_FLOAT_EQ(out.colour.at(0, 0, 0), 2);
  EXPECT_FLOAT_EQ(out.variance.at(0, 0, 0), 19.0f / 25);
}

TEST(ProgressBar, LineShowsPassSamplesAndEta) {
  EXPECT_EQ(ibl::render::ProgressBar::line("x", 5, 10, 64, 2.0),
            "x [##########..........] pass 5/10  320 spp  2.0 s  ETA 2.0 s");
  EXPECT_EQ(ibl::render::ProgressBar::line("x", 3, 0, 1, 2.0), "x pass 3  2.0 s");
}
