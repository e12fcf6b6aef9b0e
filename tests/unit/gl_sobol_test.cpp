// The GLSL Sobol sampler (shaders/common/sobol.glsl) on the GL driver against its CPU twin
// (libcommon/core/sobol.hpp), bit for bit.
#include <gtest/gtest.h>

#include "core/random.hpp"
#include "core/sobol.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

TEST(GlSobol, ShaderMatchesTheCpuTwinBitForBit) {
  test::glContext();
  constexpr int kWidth = 256, kHeight = 128;  // indices 0 .. 32767
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/sobol_grid.frag");
  const gl::FloatRenderTarget target(kWidth, kHeight);
  const gl::FullscreenTriangle triangle;
  const std::array<std::uint32_t, 3> seeds{0x9e3779b9u, 0x85ebca6bu, 0xc2b2ae35u};
  program.use();
  glUniform1i(program.requireUniform("uWidth"), kWidth);
  glUniform1i(program.requireUniform("uHeight"), kHeight);
  glUniform3ui(program.requireUniform("uSeeds"), seeds[0], seeds[1], seeds[2]);
  for (int output = 0; output < 3; ++output) {
    glUniform1i(program.requireUniform("uOutput"), output);
    target.bind();
    triangle.draw();
    const std::vector<float> px = target.readRgba();
    int mismatches = 0;
    for (std::uint32_t i = 0; i < kWidth * kHeight; ++i) {
      const float* v = &px[std::size_t(i) * 4];
      const std::uint32_t gx = (static_cast<std::uint32_t>(v[0]) << 16u) | static_cast<std::uint32_t>(v[1]);
      const std::uint32_t gy = (static_cast<std::uint32_t>(v[2]) << 16u) | static_cast<std::uint32_t>(v[3]);
      sobol::U2 c{};
      if (output == 0) c = sobol::sobol2(i);
      if (output == 1) c = sobol::sobolOwen2(i, seeds);
      if (output == 2)
        c = {sobol::owenScramble(i, seeds[0]), sobol::owenScramble(rng::pcg4d({i, i, i, i})[0], seeds[1])};
      if ((gx != c[0] || gy != c[1]) && ++mismatches <= 5)
        ADD_FAILURE() << "output " << output << " index " << i << ": GPU " << gx << "," << gy << " CPU " << c[0] << ","
                      << c[1];
    }
    EXPECT_EQ(mismatches, 0) << "output " << output;
  }
  glUseProgram(0);
}
