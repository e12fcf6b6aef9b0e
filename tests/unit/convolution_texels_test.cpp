// The convolution's CPU side: power-preserving levels, the texel list's skips
// and orders, the visible-normal cone of the sphere, and definition auto's rule.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/convolution/lobe_probe.hpp"
#include "render/render_settings.hpp"

namespace r = ibl::render;
using ibl::CubeMap;

namespace {

CubeMap noiseCube(int f) {
  CubeMap c(f, 3);
  unsigned state = 12345;
  for (auto& face : c.faces)
    for (float& v : face) {
      state = state * 1664525u + 1013904223u;
      v = static_cast<float>(state >> 8) / 16777216.0f * 3.0f;
    }
  return c;
}

double power(const CubeMap& c, int channel) {
  double p = 0;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < c.faceSize; ++j)
      for (int i = 0; i < c.faceSize; ++i)
        p += c.texel(face, i, j)[channel] * ibl::cube::texelSolidAngle(i, j, c.faceSize);
  return p;
}

}  // namespace

TEST(ConvolutionLevels, CoarserLevelsKeepThePower) {
  const CubeMap fine = noiseCube(16);
  for (int level = 1; level <= 4; ++level) {
    const CubeMap coarse = r::cubeLevel(fine, level);
    EXPECT_EQ(coarse.faceSize, 16 >> level);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(power(coarse, c) / power(fine, c), 1.0, 1e-6);
  }
  EXPECT_EQ(r::coarsestLevel(16), 4);
  EXPECT_EQ(r::coarsestLevel(24), 3);
  EXPECT_THROW(r::cubeLevel(fine, 5), ibl::ToolError);
}

TEST(ConvolutionTexels, SkipsZeroAndBelowEveryHorizonAndKeepsTheRest) {
  CubeMap c(8, 3);
  for (auto& face : c.faces) std::fill(face.begin(), face.end(), 1.0f);
  std::fill(c.faces[2].begin(), c.faces[2].end(), 0.0f);  // +Y black
  // A narrow cone of normals around +Z (10 degrees): the texels near -Z are below every horizon.
  const r::NormalCone cone{{0, 0, 1}, 10 * M_PI / 180};
  const r::TexelList list = r::convolutionTexels(c, glm::dmat3(1.0), cone, ibl::render::ConvolutionOrder::Linear);
  EXPECT_EQ(list.skippedZero, 64u);
  EXPECT_GT(list.skippedHorizon, 0u);
  EXPECT_EQ(list.texels.size() + list.skippedZero + list.skippedHorizon, 6u * 64);
  double omega = 0;
  for (const auto& t : list.texels) {
    // A kept texel has a direction within 90 + 10 degrees + its half-angle of +Z...
    const double angle = std::acos(t.world[2]);
    EXPECT_LT(angle, M_PI / 2 + cone.halfAngle + std::asin(t.sinHalfAngle) + 1e-9);
    omega += t.solidAngle;
  }
  // ...and no skipped texel could have been seen: every skipped direction lies beyond 100 degrees.
  EXPECT_LT(omega, 4 * M_PI * 5 / 6);
  // The whole hemisphere cone (a full sphere's silhouette) skips nothing but the black face.
  const r::TexelList all = r::convolutionTexels(c, glm::dmat3(1.0), {{0, 0, 1}, M_PI / 2}, r::ConvolutionOrder::Linear);
  EXPECT_EQ(all.skippedHorizon, 0u);
}

TEST(ConvolutionTexels, LuminanceOrderIsDecreasingPowerAndAPermutation) {
  const CubeMap c = noiseCube(8);
  const r::NormalCone cone{{0, 0, 1}, M_PI / 2};
  const r::TexelList linear = r::convolutionTexels(c, glm::dmat3(1.0), cone, r::ConvolutionOrder::Linear);
  const r::TexelList lum = r::convolutionTexels(c, glm::dmat3(1.0), cone, r::ConvolutionOrder::Luminance);
  ASSERT_EQ(linear.texels.size(), lum.texels.size());
  for (std::size_t k = 1; k < lum.texels.size(); ++k)
    EXPECT_GE(r::texelPower(lum.texels[k - 1]), r::texelPower(lum.texels[k]));
  double a = 0, b = 0;
  for (std::size_t k = 0; k < lum.texels.size(); ++k) {
    a += r::texelPower(linear.texels[k]);
    b += r::texelPower(lum.texels[k]);
  }
  EXPECT_NEAR(a, b, 1e-9 * a);
  // Linear is storage order: face, then row, then column.
  EXPECT_EQ(linear.texels[0].face, 0.0f);
  EXPECT_LT(linear.texels[0].a0, linear.texels[1].a0);
}

TEST(ConvolutionTexels, RotationMovesTheWorldDirections) {
  CubeMap c(4, 3);
  for (auto& face : c.faces) std::fill(face.begin(), face.end(), 1.0f);
  const glm::dmat3 r90(glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0));  // Ry(90): +Z -> +X
  const r::TexelList list = r::convolutionTexels(c, r90, {{0, 0, 1}, M_PI / 2}, r::ConvolutionOrder::Linear);
  // Texel 0 is on +X: its world direction has gone to -Z.
  EXPECT_LT(list.texels[0].world[2], -0.5f);
}

TEST(ConvolutionTexels, SphereNormalConeFollowsTheCamera) {
  r::RenderSettings s;
  s.width = s.height = 8;
  const r::NormalCone ortho = r::sphereNormalCone(s);
  // The pixel centre (0.5, 3.5) of 8x8: x = -0.9625, y = -0.1375, N.z = 0.2339.
  EXPECT_NEAR(ortho.halfAngle, std::acos(0.23385359) + 1e-4, 1e-6);
  s.camera = r::Camera::Persp;
  s.fovDeg = 40;
  const double d = 1.1 / std::tan(20 * M_PI / 180);
  EXPECT_NEAR(r::sphereNormalCone(s).halfAngle, std::acos(1 / d), 1e-12);
}

TEST(ConvolutionDefinition, AutoRule) {
  const double lambert = std::sqrt(1.5 * M_PI);
  EXPECT_EQ(r::cellsForWidth(lambert, 4), 1);
  EXPECT_EQ(r::cellsForWidth(lambert, 512), 1);
  EXPECT_EQ(r::cellsForWidth(0.03, 64), 5);   // 4 x (2/64) / 0.03 = 4.17
  EXPECT_EQ(r::cellsForWidth(0.03, 128), 3);  // 2.08
  EXPECT_EQ(r::cellsForWidth(0.03, 512), 1);
}

TEST(ConvolutionOptions, Parse) {
  EXPECT_EQ(r::parseConvolutionDefinition("auto"), 0);
  EXPECT_EQ(r::parseConvolutionDefinition("3"), 3);
  for (const char* bad : {"0", "-1", "", "2.5", "x"})
    EXPECT_THROW(r::parseConvolutionDefinition(bad), ibl::ToolError) << bad;
  EXPECT_EQ(r::parseLevel("auto"), -1);
  EXPECT_EQ(r::parseLevel("0"), 0);
  for (const char* bad : {"-1", "", "one"}) EXPECT_THROW(r::parseLevel(bad), ibl::ToolError) << bad;
  r::RenderSettings s;
  r::parsePasses("auto", s);
  EXPECT_TRUE(s.passesAuto);
  r::parsePasses("12", s);
  EXPECT_FALSE(s.passesAuto);
  EXPECT_EQ(s.passes, 12);
  EXPECT_THROW(r::parsePasses("many", s), ibl::ToolError);
  EXPECT_EQ(r::parseConvolutionOrder("linear"), r::ConvolutionOrder::Linear);
  EXPECT_THROW(r::parseConvolutionOrder("random"), ibl::ToolError);
}
