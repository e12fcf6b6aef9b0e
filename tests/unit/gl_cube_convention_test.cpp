// CONVENTIONS' cube-face table on the real driver: a face image uploaded row 0
// first with glTexImage2D, sampled through a samplerCube at the centre
// direction of texel (i, j) from ibl::cube::texelCenterDirection, must give
// back exactly texel (i, j) of that face.
#include <gtest/gtest.h>

#include "envmap/cube.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

void checkFaceSize(int F) {
  // Every texel holds its own address (face, i, j, 1).
  CubeMap cube(F, 4);
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        float* t = cube.texel(face, i, j);
        t[0] = float(face), t[1] = float(i), t[2] = float(j), t[3] = 1.0f;
      }
  // createFloatCubeTexture calls glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, ...) with
  // cube.faces[face], row 0 first and unflipped: the upload under test.
  const gl::Texture cubeTex = gl::createFloatCubeTexture(cube);

  // Pixel (face * F + i, j) of a 6F x F image holds the direction to look up.
  Image directions(cube::kFaces * F, F, 4);
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        const glm::dvec3 d = cube::texelCenterDirection(face, i, j, F);
        for (int c = 0; c < 3; ++c) directions.at(face * F + i, j, c) = static_cast<float>(d[c]);
      }
  const gl::Texture dirTex = gl::createFloatTexture2D(directions);

  const gl::FloatRenderTarget target(directions.width, directions.height);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/cube_lookup.frag");
  target.clear();
  program.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cubeTex.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, dirTex.id());
  glUniform1i(program.requireUniform("uCube"), 0);
  glUniform1i(program.requireUniform("uDirections"), 1);
  gl::FullscreenTriangle().draw();
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);

  const Image got = target.readImage();
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < F; ++j)
      for (int i = 0; i < F; ++i) {
        const int x = face * F + i;
        ASSERT_EQ(got.at(x, j, 0), face) << "F=" << F << " face " << face << " texel (" << i << ", " << j << ")";
        ASSERT_EQ(got.at(x, j, 1), i) << "F=" << F << " face " << face << " texel (" << i << ", " << j << ")";
        ASSERT_EQ(got.at(x, j, 2), j) << "F=" << F << " face " << face << " texel (" << i << ", " << j << ")";
        ASSERT_EQ(got.at(x, j, 3), 1.0f);
      }
}

}  // namespace

TEST(GlCubeConvention, EveryTexelComesBackFromItsCentreDirection) {
  test::glContext();
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // the project's setting; must not move texel centres
  for (int F : {1, 2, 5, 16, 64}) {
    SCOPED_TRACE("face size " + std::to_string(F));
    checkFaceSize(F);
    if (HasFatalFailure()) return;
  }
}
