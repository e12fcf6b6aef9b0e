// Cube layouts, metadata checks, seamless cube lookups and the resampling helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/cube_to_latlong.hpp"
#include "envmap/fast_atan2.hpp"
#include "envmap/latlong.hpp"
#include "envmap/latlong_to_cube.hpp"
#include "image/image_io.hpp"

using namespace ibl;

namespace {

// A cube whose texels hold (face, i, j) so any misplacement shows.
CubeMap labelledCube(int F) {
  CubeMap cube(F, 3);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        float* t = cube.texel(f, i, j);
        t[0] = static_cast<float>(f), t[1] = static_cast<float>(i), t[2] = static_cast<float>(j);
      }
  return cube;
}

void expectSameCube(const CubeMap& a, const CubeMap& b) {
  ASSERT_EQ(a.faceSize, b.faceSize);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(a.faces[f], b.faces[f]) << cube::faceNames()[f];
}

std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() / ("brdfibl-layout-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(CubeLayout, PackUnpackRoundTripsEveryLayout) {
  const CubeMap cube = labelledCube(5);
  for (CubeLayout l : {CubeLayout::Strip, CubeLayout::HCross, CubeLayout::VCross}) {
    const Image packed = packCube(cube, l);
    EXPECT_EQ(packed.metadata.at(cubemeta::kLayout), layoutName(l));
    expectSameCube(unpackCube(packed, "mem"), cube);
  }
}

TEST(CubeLayout, VerticalCrossTurnsNegativeZ) {
  const CubeMap cube = labelledCube(4);
  const Image v = packCube(cube, CubeLayout::VCross);
  // Cell (1, 3): its top-left pixel is -Z's bottom-right texel.
  EXPECT_EQ(v.at(4, 12, 0), 5.0f);
  EXPECT_EQ(v.at(4, 12, 1), 3.0f);
  EXPECT_EQ(v.at(4, 12, 2), 3.0f);
}

TEST(CubeLayout, FilesRoundTripAndReadersCheckMetadata) {
  const auto dir = tempDir();
  const CubeMap cube = labelledCube(3);
  for (CubeLayout l : {CubeLayout::Strip, CubeLayout::HCross, CubeLayout::VCross, CubeLayout::Faces}) {
    const auto path = dir / (layoutName(l) + (l == CubeLayout::Faces ? "_%.exr" : ".exr"));
    writeCube(path, cube, l, {});
    expectSameCube(readCube(path), cube);
  }
  // A strip without metadata, or with another face order, is refused.
  Image bare = packCube(cube, CubeLayout::Strip);
  bare.metadata.clear();
  writeImage(dir / "bare.exr", bare);
  EXPECT_THROW(readCube(dir / "bare.exr"), ToolError);
  Image reordered = packCube(cube, CubeLayout::Strip);
  reordered.metadata[cubemeta::kFaceOrder] = "+X +Y +Z -X -Y -Z";
  writeImage(dir / "reordered.exr", reordered);
  EXPECT_THROW(readCube(dir / "reordered.exr"), ToolError);
  // A faces file claiming to be another face is refused.
  writeCube(dir / "swap_%.exr", cube, CubeLayout::Faces, {});
  std::filesystem::copy_file(dir / "swap_px.exr", dir / "swap_nx.exr",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_THROW(readCube(dir / "swap_%.exr"), ToolError);
  std::filesystem::remove_all(dir);
}

TEST(CubeLayout, NoTemporaryFilesLeftBehind) {
  const auto dir = tempDir();
  writeCube(dir / "c.exr", labelledCube(2), CubeLayout::HCross, {});
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  std::filesystem::remove_all(dir);
}

TEST(FastAtan2, WithinTenToTheMinusSevenEverywhere) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double y = u(rng) * std::pow(10.0, 3 * u(rng)), x = u(rng) * std::pow(10.0, 3 * u(rng));
    worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
  }
  for (double y : {0.0, 1.0, -1.0})
    for (double x : {0.0, 1.0, -1.0}) worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
  EXPECT_LT(worst, 1e-7);
}

TEST(Resample, DefaultFaceSizeRule) {
  EXPECT_EQ(defaultFaceSize(2048), 656);  // 2048 / pi = 651.9
  EXPECT_EQ(defaultFaceSize(1024), 328);
  EXPECT_EQ(defaultFaceSize(8), 8);
  for (int w = 16; w <= 16384; w *= 2) {
    const int F = defaultFaceSize(w);
    EXPECT_EQ(F % 8, 0);
    EXPECT_GE(F, w / latlong::kPi);
    EXPECT_LT(F - 8, w / latlong::kPi);
  }
}

TEST(Resample, CubeBilinearIsContinuousAcrossFaceEdges) {
  // A smooth function of direction stored in a cube: lookups just either side
  // of every face edge agree (no seam), and match the function closely.
  const int F = 32;
  CubeMap cube(F, 1);
  auto fn = [](const glm::dvec3& d) { return 1.0 + 0.5 * d.x + 0.25 * d.y * d.z; };
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i)
        cube.texel(f, i, j)[0] = static_cast<float>(fn(cube::texelCenterDirection(f, i, j, F)));
  double worstJump = 0.0, worstError = 0.0;
  for (int f = 0; f < 6; ++f)
    for (double t = -0.95; t <= 0.95; t += 0.05)
      for (const auto& [a, b] : {std::pair{1.0, t}, {-1.0, t}, {t, 1.0}, {t, -1.0}}) {
        const glm::dvec3 edge = glm::normalize(cube::faceDirection(f, a, b));
        const glm::dvec3 inward = glm::normalize(cube::faceDirection(f, 0.999 * a, 0.999 * b));
        const glm::dvec3 outward = glm::normalize(2.0 * edge - inward);
        float in = 0, out = 0;
        sampleCubeBilinear(cube, inward, &in);
        sampleCubeBilinear(cube, outward, &out);
        worstJump = std::max(worstJump, static_cast<double>(std::abs(in - out)));
        worstError = std::max(worstError, std::abs(in - fn(inward)));
      }
  EXPECT_LT(worstJump, 2e-3);
  EXPECT_LT(worstError, 5e-3);
}

TEST(Resample, LatlongToCubeOfAFurnaceIsExactlyOne) {
  Image furnace(64, 32, 3);
  std::fill(furnace.pixels.begin(), furnace.pixels.end(), 1.0f);
  for (int F : {1, 2, 3, 8, 24}) {
    const CubeMap cube = latlongToCube(furnace, F, 2);
    for (int f = 0; f < 6; ++f)
      for (float v : cube.faces[f]) ASSERT_NEAR(v, 1.0f, 2e-6f) << "F=" << F << " face " << f;
  }
}
