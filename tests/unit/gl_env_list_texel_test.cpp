// The environment sample list (shaders/env/env_sample_list.frag) gives each entry the
// radiance and pdf of the texel it was drawn from (issue 18, item 2). A lookup at the sampled
// direction itself may round onto a neighbouring texel near an edge; at 512 faces that is
// about one entry in 10^4, which this test would see among its 2^20 entries.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl_test_context.hpp"
#include "render/montecarlo/env_sample_list.hpp"
#include "render/radiance_cube.hpp"

using namespace ibl;

namespace {

// Every texel's radiance names it: (i + 1, j + 1, face + 1), exact in float, and the map's
// power varies over the sphere so the table is far from uniform.
CubeMap namedTexelCube(int F) {
  CubeMap cube(F, 3);
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        float* t = cube.texel(face, i, j);
        t[0] = float(i + 1), t[1] = float(j + 1), t[2] = float(face + 1);
      }
  return cube;
}

}  // namespace

TEST(GlEnvSampleList, EachEntryReadsTheTexelItWasDrawnFrom) {
  test::glContext();
  const int F = 512;
  const CubeMap cube = namedTexelCube(F);
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  const gl::Texture radiance = render::uploadRadianceCube(cube, &dist);
  const gl::EnvSamplingTextures table(dist);
  const render::EnvSampleList list(65536);
  render::RenderSettings settings;
  settings.seed = 5;
  constexpr int kCubeUnit = 0, kTableUnit = 1;
  std::size_t wrongTexel = 0, wrongPdf = 0, entries = 0;
  for (std::uint32_t draw = 0; draw < 16; ++draw) {
    glActiveTexture(GL_TEXTURE0 + kCubeUnit);
    glBindTexture(GL_TEXTURE_CUBE_MAP, radiance.id());
    list.draw(table, kCubeUnit, kTableUnit, kTableUnit + 1, settings, 0u, draw * 64u);
    const Image dp = list.readDirectionPdf(), rad = list.readRadiance();
    for (int y = 0; y < dp.height; ++y)
      for (int x = 0; x < dp.width; ++x, ++entries) {
        // Images read back top row first; the list's row 0 is GL's bottom row.
        const std::uint32_t k = std::uint32_t(dp.height - 1 - y) * std::uint32_t(list.width()) + std::uint32_t(x);
        const rng::U4 key{k, 0u, draw * 64u, settings.seed ^ 0x656e766cu};
        const rng::U4 u = rng::randomBlock(key, 1u);
        const EnvSample c =
            sampleEnv(dist, rng::randomBlock(key, 0u), glm::vec2(rng::unitFloat(u[0]), rng::unitFloat(u[1])));
        const bool same = rad.at(x, y, 0) == float(c.i + 1) && rad.at(x, y, 1) == float(c.j + 1) &&
                          rad.at(x, y, 2) == float(c.face + 1);
        wrongTexel += !same;
        wrongPdf += !(std::abs(dp.at(x, y, 3) / c.pdf - 1.0f) < 1e-5f);
      }
  }
  EXPECT_EQ(entries, std::size_t(16) * 65536);
  EXPECT_EQ(wrongTexel, 0u) << "entries whose radiance is another texel's";
  EXPECT_EQ(wrongPdf, 0u) << "entries whose pdf is not their texel's";
}
