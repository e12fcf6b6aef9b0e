// Readback and 2D upload orientation: row 0 is the top in both directions.
#include <gtest/gtest.h>

#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

TEST(GlRenderTarget, ReadbackRowZeroIsTheTop) {
  test::glContext();
  const int W = 5, H = 3;
  const gl::FloatRenderTarget target(W, H);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/fragcoord.frag");
  target.clear();
  program.use();
  gl::FullscreenTriangle().draw();
  const Image image = target.readImage();
  ASSERT_EQ(image.channels, 4);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      EXPECT_EQ(image.at(x, y, 0), x + 0.5f);
      EXPECT_EQ(image.at(x, y, 1), H - 1 - y + 0.5f) << "row " << y;  // GL y grows upward
    }
}

TEST(GlRenderTarget, UploadedImageComesBackUnchanged) {
  test::glContext();
  Image in(7, 4, 4);
  for (std::size_t k = 0; k < in.pixels.size(); ++k) in.pixels[k] = static_cast<float>(k) * 0.25f - 3.0f;
  const gl::Texture texture = gl::createFloatTexture2D(in);
  const gl::FloatRenderTarget target(in.width, in.height);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/texel_fetch.frag");
  target.clear();
  program.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glUniform1i(program.requireUniform("uImage"), 0);
  gl::FullscreenTriangle().draw();
  EXPECT_EQ(target.readRgba(), std::vector<float>(in.pixels.begin(), in.pixels.end()));
}

TEST(GlObjects, MoveTransfersOwnership) {
  test::glContext();
  gl::Texture a = gl::Texture::create();
  const GLuint id = a.id();
  ASSERT_NE(id, 0u);
  glBindTexture(GL_TEXTURE_2D, id);  // a name becomes a texture object when first bound
  glBindTexture(GL_TEXTURE_2D, 0);
  ASSERT_TRUE(glIsTexture(id));
  gl::Texture b = std::move(a);
  EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): checking the moved-from state
  EXPECT_EQ(b.id(), id);
  b.reset();
  EXPECT_FALSE(glIsTexture(id));
}
