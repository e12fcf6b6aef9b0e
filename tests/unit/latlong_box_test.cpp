// latlong2cube's box reconstruction: the map as piecewise constant, its exact footprint means.
// (The comparison with an independent NumPy integration is tests/python/test_reconstruction.py.)
#include <gtest/gtest.h>

#include <random>

#include "envmap/cube.hpp"
#include "envmap/latlong.hpp"
#include "envmap/latlong_to_cube.hpp"

using namespace ibl;

namespace {

Image randomMap(int W, unsigned seed) {
  Image map(W, W / 2, 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : map.pixels) v = u(rng);
  return map;
}

double mapPower(const Image& map, int channel) {
  double sum = 0.0;
  for (int j = 0; j < map.height; ++j)
    for (int i = 0; i < map.width; ++i)
      sum += map.pixels[map.index(i, j) + channel] * latlong::texelSolidAngle(j, map.width, map.height);
  return sum;
}

double cubePower(const CubeMap& cube, int channel) {
  const cube::FaceSolidAngles angles(cube.faceSize);
  double sum = 0.0;
  for (int f = 0; f < cube::kFaces; ++f)
    for (int j = 0; j < cube.faceSize; ++j)
      for (int i = 0; i < cube.faceSize; ++i) sum += cube.texel(f, i, j)[channel] * angles.at(i, j);
  return sum;
}

}  // namespace

TEST(LatlongBox, AConstantMapGivesTheConstant) {
  for (int W : {6, 8, 10, 64})
    for (int F : {1, 2, 3, 8, 17}) {
      Image map(W, W / 2, 3);
      std::fill(map.pixels.begin(), map.pixels.end(), 2.5f);
      const CubeMap cube = latlongToCube(map, F, 2, Reconstruction::Box);
      EXPECT_EQ(cube.reconstruction, Reconstruction::Box);
      for (int f = 0; f < cube::kFaces; ++f)
        for (float v : cube.faces[f]) ASSERT_NEAR(v, 2.5f, 2.5f * 3e-7f) << "W=" << W << " F=" << F << " face " << f;
    }
}

// Exact integration keeps the power to rounding, with W a multiple of 4 (pieces shared by
// quarter turns) or not, and a texel 1e8 times the rest in the polar row: 1e-7, the float32
// rounding of the few texels that hold it (measured: at most 2.8e-8).
TEST(LatlongBox, KeepsThePower) {
  for (int W : {10, 32})
    for (int F : {1, 4, 7, 64, 256}) {
      Image map = randomMap(W, static_cast<unsigned>(W * 1000 + F));
      map.pixels[map.index(3, 0)] = 1e8f;
      const CubeMap cube = latlongToCube(map, F, 2, Reconstruction::Box);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(cubePower(cube, c) / mapPower(map, c), 1.0, 1e-7) << W << " " << F;
    }
}

// A cube texel whose centre and corners lie well inside one map cell (here: far finer
// texels than cells) is exactly that cell's value; bilinear is not.
TEST(LatlongBox, ATexelInsideOneCellIsThatCell) {
  const int W = 16, F = 64;
  const Image map = randomMap(W, 5);
  const CubeMap box = latlongToCube(map, F, 2, Reconstruction::Box);
  const CubeMap bilinear = latlongToCube(map, F, 2, Reconstruction::Bilinear);
  int inside = 0;
  double worstBilinear = 0.0;
  for (int f = 0; f < cube::kFaces; ++f)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        // The cell of each corner and of the centre, with a margin of a tenth of a cell.
        bool oneCell = true;
        glm::ivec2 cell(-1);
        for (double da : {0.0, 0.5, 1.0})
          for (double db : {0.0, 0.5, 1.0}) {
            const glm::dvec3 d = cube::faceDirection(f, 2.0 * (i + da) / F - 1.0, 2.0 * (j + db) / F - 1.0);
            const glm::dvec2 uv = latlong::uvOf(d) * glm::dvec2(W, W / 2);
            const glm::dvec2 frac = uv - glm::floor(uv);
            const glm::ivec2 c(glm::floor(uv));
            oneCell =
                oneCell && frac.x > 0.1 && frac.x < 0.9 && frac.y > 0.1 && frac.y < 0.9 && (cell.x < 0 || c == cell);
            cell = c;
          }
        if (!oneCell) continue;
        ++inside;
        const float* expected = &map.pixels[map.index(cell.x, cell.y)];
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(box.texel(f, i, j)[c], expected[c], 3e-7f * expected[c] + 1e-7f) << f << " " << i << " " << j;
          worstBilinear =
              std::max(worstBilinear, static_cast<double>(std::abs(bilinear.texel(f, i, j)[c] - expected[c])));
        }
      }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(worstBilinear, 0.1);
}
