// The renderer's radiance cube (libcommon/render/radiance_cube): its alpha is each
// texel's table probability, so ibl_pdfEnvOfTexel from one cube fetch equals
// ibl_pdfEnv from the table, for any direction, on the GL driver.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "env_test_maps.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "gl_test_context.hpp"
#include "render/radiance_cube.hpp"

using namespace ibl;

namespace {

// pdfEnvOfTexel and pdfEnv at W x H random directions (and the radiance's luminance).
Image pdfPairs(const CubeMap& cube, const EnvDistribution& dist, int w, int h) {
  Image directions(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const rng::U4 b = rng::pcg4d({std::uint32_t(x), std::uint32_t(y), 7u, 3u});
      for (int c = 0; c < 3; ++c) directions.at(x, y, c) = rng::unitFloat(b[c]) * 2.0f - 1.0f;
    }
  const gl::Texture dirTex = gl::createFloatTexture2D(directions);
  const gl::Texture cubeTex = render::uploadRadianceCube(cube, &dist);
  const gl::EnvSamplingTextures table(dist);
  const gl::FloatRenderTarget target(w, h);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/env_pdf_of_texel.frag");
  target.clear();
  program.use();
  table.bind(program, 2);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cubeTex.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, dirTex.id());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.requireUniform("uCube"), 0);
  glUniform1i(program.requireUniform("uDirections"), 1);
  target.bind();
  gl::FullscreenTriangle().draw();
  return target.readImage();
}

}  // namespace

TEST(GlRadianceCube, PdfFromTheCubesAlphaEqualsTheTablesPdfEnv) {
  test::glContext();
  for (int F : {7, 64}) {
    SCOPED_TRACE("face size " + std::to_string(F));
    CubeMap cube = test::hashedCube(F, 0.0f, 1.0f, 5);
    for (auto& face : cube.faces)
      for (float& v : face) v = 0.01f + v * v * v;
    const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
    const Image got = pdfPairs(cube, dist, 256, 256);
    std::size_t off = 0, nonUniform = 0;
    for (int y = 0; y < got.height; ++y)
      for (int x = 0; x < got.width; ++x) {
        const float fromAlpha = got.at(x, y, 0), fromTable = got.at(x, y, 1);
        ASSERT_GT(fromTable, 0.0f);
        off += std::abs(fromAlpha / fromTable - 1.0f) > 1e-5f;  // only on a texel border may the two pick apart
        nonUniform += std::abs(fromTable * 4.0f * float(M_PI) - 1.0f) > 0.05f;
      }
    EXPECT_LE(off, 2u);
    EXPECT_GT(nonUniform, 60000u);  // the map is far from uniform: the test would see a wrong texel
  }
}

TEST(GlRadianceCube, BlackMapFallsBackToTheUniformPdf) {
  test::glContext();
  const CubeMap cube(4, 3);  // all zero
  const EnvDistribution dist = buildEnvDistribution(cube, "mem", {});
  ASSERT_TRUE(dist.info.uniformFallback());
  const Image got = pdfPairs(cube, dist, 16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_FLOAT_EQ(got.at(x, y, 0), 1.0f / (4.0f * float(M_PI)));
}

TEST(GlRadianceCube, DistributionOfAnotherFaceSizeIsRefused) {
  test::glContext();
  const CubeMap small = test::hashedCube(4, 0.1f, 1.0f, 1);
  const EnvDistribution dist = buildEnvDistribution(test::hashedCube(5, 0.1f, 1.0f, 1), "mem", {});
  EXPECT_THROW(render::uploadRadianceCube(small, &dist), ToolError);
}
