// Direction <-> texel maps for lat-long and cube maps, and texel solid angles.
#include <gtest/gtest.h>

#include <cmath>

#include "envmap/cube.hpp"
#include "envmap/latlong.hpp"

using namespace ibl;

namespace {
constexpr double kPi = latlong::kPi;
}

TEST(Latlong, DocumentedDirections) {
  // u = 0.5 looks toward -Z, 0.75 toward +X, 0.25 toward -X, 0 toward +Z; v = 0 is +Y.
  auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(latlong::direction(0.5, 0.5), {0, 0, -1}));
  EXPECT_TRUE(near(latlong::direction(0.75, 0.5), {1, 0, 0}));
  EXPECT_TRUE(near(latlong::direction(0.25, 0.5), {-1, 0, 0}));
  EXPECT_TRUE(near(latlong::direction(0.0, 0.5), {0, 0, 1}));
  EXPECT_TRUE(near(latlong::direction(0.3, 0.0), {0, 1, 0}));
  EXPECT_TRUE(near(latlong::direction(0.3, 1.0), {0, -1, 0}));
}

TEST(Latlong, TexelCentreRoundTripEverywhere) {
  for (int H : {1, 2, 7, 64, 513}) {
    const int W = 2 * H;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const glm::ivec2 t = latlong::texelOf(latlong::texelCenterDirection(i, j, W, H), W, H);
        ASSERT_EQ(t.x, i) << "H=" << H << " j=" << j;
        ASSERT_EQ(t.y, j) << "H=" << H << " i=" << i;
      }
  }
}

TEST(Latlong, SeamAndPoles) {
  // Just either side of the phi seam (+Z) land in the first and last columns.
  const int W = 512, H = 256;
  EXPECT_EQ(latlong::texelOf({-1e-9, 0, 1}, W, H).x, 0);
  EXPECT_EQ(latlong::texelOf({1e-9, 0, 1}, W, H).x, W - 1);
  EXPECT_EQ(latlong::texelOf({0, 1, 0}, W, H).y, 0);
  EXPECT_EQ(latlong::texelOf({0, -1, 0}, W, H).y, H - 1);
  const glm::dvec2 uv = latlong::uvOf({-1e-300, 0, 1});
  EXPECT_GE(uv.x, 0.0);
  EXPECT_LT(uv.x, 1.0);
}

TEST(Latlong, SolidAnglesSumToFourPi) {
  for (int H : {1, 3, 256, 1024, 4096}) {
    double sum = 0;
    for (int j = 0; j < H; ++j) sum += latlong::texelSolidAngle(j, 2 * H, H) * (2 * H);
    EXPECT_NEAR(sum / (4 * kPi), 1.0, 1e-12) << H;
  }
}

TEST(Cube, DocumentedFaceTable) {
  // Face centres point along their axes; (a, b) = (1, 1) is the bottom-right corner of the face image.
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) EXPECT_EQ(cube::faceDirection(f, 0, 0), axes[f]);
  EXPECT_EQ(cube::faceDirection(0, 1, 1), glm::dvec3(1, -1, -1));
  EXPECT_EQ(cube::faceDirection(1, 1, 1), glm::dvec3(-1, -1, 1));
  EXPECT_EQ(cube::faceDirection(2, 1, 1), glm::dvec3(1, 1, 1));
  EXPECT_EQ(cube::faceDirection(3, 1, 1), glm::dvec3(1, -1, -1));
  EXPECT_EQ(cube::faceDirection(4, 1, 1), glm::dvec3(1, -1, 1));
  EXPECT_EQ(cube::faceDirection(5, 1, 1), glm::dvec3(-1, -1, -1));
}

TEST(Cube, TexelCentreRoundTripEveryTexel) {
  for (int F : {1, 2, 3, 8, 33, 128}) {
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < F; ++j)
        for (int i = 0; i < F; ++i) {
          const cube::Texel t = cube::texelOf(cube::texelCenterDirection(f, i, j, F), F);
          ASSERT_EQ(t, (cube::Texel{f, i, j})) << "F=" << F;
        }
  }
}

TEST(Cube, FaceCoordInvertsFaceDirectionUpToEdgesAndCorners) {
  // Inside each face and right at its edges and corners, faceCoordOf returns the
  // same face (edges belong to the face the major-axis rule picks) and coordinates.
  const double coords[] = {-1.0, -0.999999, -0.5, 0.0, 0.25, 0.999999, 1.0};
  for (int f = 0; f < 6; ++f)
    for (double a : coords)
      for (double b : coords) {
        const glm::dvec3 d = cube::faceDirection(f, a, b);
        const cube::FaceCoord fc = cube::faceCoordOf(d * 3.7);
        const glm::dvec3 back = cube::faceDirection(fc.face, fc.a, fc.b);
        EXPECT_NEAR(glm::length(glm::normalize(back) - glm::normalize(d)), 0.0, 1e-12);
        if (std::abs(a) < 1 && std::abs(b) < 1) {
          EXPECT_EQ(fc.face, f);
          EXPECT_NEAR(fc.a, a, 1e-12);
          EXPECT_NEAR(fc.b, b, 1e-12);
        }
        EXPECT_LE(std::abs(fc.a), 1.0);
        EXPECT_LE(std::abs(fc.b), 1.0);
      }
}

TEST(Cube, SolidAnglesSumToFourPi) {
  for (int F = 1; F <= 2048; F = F < 8 ? F + 1 : F * 2) {
    double sum = 0;
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) sum += cube::texelSolidAngle(i, j, F);
    EXPECT_NEAR(6 * sum / (4 * kPi), 1.0, 1e-6) << "F=" << F;
  }
  EXPECT_NEAR(cube::texelSolidAngle(0, 0, 1), 4 * kPi / 6, 1e-12);
}

TEST(Cube, FaceSolidAngleTableEqualsThePerTexelFormula) {
  for (int F : {1, 2, 5, 64, 257}) {
    const cube::FaceSolidAngles table(F);
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i)
        ASSERT_EQ(table.at(i, j), cube::texelSolidAngle(i, j, F)) << F << " " << i << " " << j;
  }
}

TEST(Cube, SolidAngleMatchesNumericalIntegral) {
  // A corner texel and a centre texel of F = 5, against a fine midpoint rule of dA/(1+x^2+y^2)^1.5.
  const int F = 5, N = 400;
  for (auto [i, j] : {std::pair{0, 0}, std::pair{2, 2}, std::pair{4, 1}}) {
    double sum = 0;
    for (int q = 0; q < N; ++q)
      for (int p = 0; p < N; ++p) {
        const double x = 2.0 * (i + (p + 0.5) / N) / F - 1, y = 2.0 * (j + (q + 0.5) / N) / F - 1;
        sum += std::pow(1 + x * x + y * y, -1.5);
      }
    sum *= (2.0 / F / N) * (2.0 / F / N);
    EXPECT_NEAR(cube::texelSolidAngle(i, j, F) / sum, 1.0, 1e-5);
  }
}
