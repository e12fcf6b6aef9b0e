// The entries a pixel's samples take from the environment sample list (render/lib/env_list.glsl),
// on the GL driver against the rule of docs/env-sampling.md and docs/samplers.md: random
// (o + s - first) mod M, o the pixel's offset for the draw; sobol (q xor o) mod M, q the sample's
// sequence index and o the pixel's shuffle seed. The shader computes that once before its loop
// (ibl_envListCursor) and steps across the list's end without the mask; each case has pixels
// whose run of samples wraps there, and lists one row (M < 64) and several rows wide.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

struct Case {
  int m;          // list size
  int first;      // the draw's first pass-local sample
  int count;      // its samples
  unsigned pass;  // the pass
  int perPass;    // samples per pass (sobol's sequence index pass * perPass + s)
};

// Each entry's .x is its own index k; the list texture is min(M, 64) wide, as the renderer's.
gl::FloatRenderTarget indexList(int m) {
  const int width = std::min(m, 64), height = m / width;
  gl::FloatRenderTarget list(width, height, 2);
  std::vector<float> texels(static_cast<std::size_t>(m) * 4, 0.0f);
  for (int k = 0; k < m; ++k) texels[static_cast<std::size_t>(k) * 4] = float(k);
  glBindTexture(GL_TEXTURE_2D, list.texture(0));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, texels.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return list;
}

void expectEntries(bool sobol, const Case& c) {
  constexpr int kPixels = 256;
  constexpr std::uint32_t kSeed = 11u;
  const gl::ShaderProgram program = gl::loadProgram(
      gl::kFullscreenVertexShader, sobol ? "test/env_list_cursor_sobol.frag" : "test/env_list_cursor_random.frag");
  const gl::FloatRenderTarget list = indexList(c.m);
  const gl::FloatRenderTarget out(kPixels, c.count);
  program.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, list.texture(0));
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, list.texture(1));
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.requireUniform("ibl_uEnvListDirectionPdf"), 0);
  glUniform1i(program.uniform("ibl_uEnvListRadiance"), 1);
  glUniform1ui(program.requireUniform("ibl_uEnvListMask"), static_cast<GLuint>(c.m - 1));
  glUniform1i(program.requireUniform("ibl_uFirst"), c.first);
  glUniform1ui(program.requireUniform("ibl_uPass"), c.pass);
  glUniform1ui(program.requireUniform("ibl_uSeed"), kSeed);
  if (sobol) glUniform1i(program.requireUniform("ibl_uPassSamples"), c.perPass);
  out.bind();
  gl::FullscreenTriangle().draw();
  const std::vector<float> px = out.readRgba();  // top row first: sample first + count - 1
  const auto mask = static_cast<std::uint32_t>(c.m - 1);
  int wrong = 0, wrapped = 0;
  for (int x = 0; x < kPixels; ++x) {
    const auto pixel = static_cast<std::uint32_t>(x);
    const std::uint32_t o = sobol ? rng::pcg4d({pixel, 1u, kSeed, 0x736f626cu})[0]
                                  : rng::pcg4d({pixel, c.pass, std::uint32_t(c.first), kSeed ^ 0x6f666673u})[0];
    const std::uint32_t start = sobol ? (c.pass * std::uint32_t(c.perPass) + std::uint32_t(c.first)) & mask : o & mask;
    wrapped += start + std::uint32_t(c.count) > std::uint32_t(c.m);
    for (int j = 0; j < c.count; ++j) {
      const auto s = static_cast<std::uint32_t>(c.first + j);
      const std::uint32_t q = c.pass * static_cast<std::uint32_t>(c.perPass) + s;
      const std::uint32_t k = sobol ? ((q ^ o) & mask) : ((o + s - std::uint32_t(c.first)) & mask);
      const float got = px[(static_cast<std::size_t>(c.count - 1 - j) * kPixels + x) * 4];
      if (got != float(k) && ++wrong <= 5)
        ADD_FAILURE() << (sobol ? "sobol" : "random") << " M " << c.m << " pixel " << x << " sample " << s << ": entry "
                      << got << ", want " << k;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(wrapped, 0) << "no pixel's run wraps at M " << c.m;
}

}  // namespace

TEST(GlEnvListCursor, RandomTakesConsecutiveEntriesModM) {
  test::glContext();
  for (const Case& c : {Case{16, 0, 16, 0u, 16}, Case{64, 48, 16, 3u, 64}, Case{1024, 112, 64, 7u, 256}})
    expectEntries(false, c);
}

TEST(GlEnvListCursor, SobolTakesTheShiftedSequenceIndexModM) {
  test::glContext();
  // The renderer's sobol draws never straddle a block of M sequence indices; the cursor holds
  // for any run, and these wrap (the sequence index of sample first mod M is 8, 40 and 966).
  for (const Case& c : {Case{16, 8, 16, 0u, 16}, Case{64, 40, 32, 5u, 64}, Case{1024, 100, 64, 9u, 210}})
    expectEntries(true, c);
}
