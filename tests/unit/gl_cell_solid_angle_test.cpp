// The convolution's sub-cell solid angles (shaders/render/lib/cell_solid_angle.glsl) on the GL
// driver: each K x K set adds up to its texel's exact (corner formula, double) solid angle within
// float rounding, and each cell is its own exact value, at the coarse face sizes where the cells
// are largest and past 128 cells per face side, where the shader switches to 2x2 Gauss-Legendre
// (docs/convolution-accuracy.md). The 2x2 Gauss-Legendre rule used before missed a
// texel by 5.8e-3 at F = 1, K = 2.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "envmap/cube.hpp"
#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

constexpr double kUlp = std::numeric_limits<float>::epsilon();  // 2^-23

// The shader's solid angle of every sub-cell of one face of size F at K cells per side,
// row-major over the (F K) x (F K) grid of sub-cells.
std::vector<float> cellSolidAngles(const gl::ShaderProgram& program, int faceSize, int cells) {
  const int side = faceSize * cells;
  const gl::FloatRenderTarget target(side, side);
  const gl::FullscreenTriangle triangle;
  target.clear();
  program.use();
  glUniform1i(program.requireUniform("uFaceSize"), faceSize);
  glUniform1i(program.requireUniform("uCells"), cells);
  triangle.draw();
  const std::vector<float> rgba = target.readRgba();
  std::vector<float> out(static_cast<std::size_t>(side) * side);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = rgba[4 * k];
  return out;
}

}  // namespace

TEST(GlCellSolidAngle, SubCellsSumToTheirTexelsExactSolidAngle) {
  test::glContext();
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/cell_solid_angle.frag");
  double worstCell = 0, worstTexel = 0;
  for (int f : {1, 2, 4, 8, 16})                  // 8 and 16: up to 256 cells per face side, the Gauss-Legendre form's
    for (int k = f == 1 ? 2 : 1; k <= 16; ++k) {  // a whole face is never a sub-cell (K = 1: the CPU's value)
      const std::vector<float> cells = cellSolidAngles(program, f, k);
      const int side = f * k;
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
          // Each cell is a sub-texel of face size F K: its exact value in double.
          const double exact = cube::texelSolidAngle(x, y, side);
          const double rel = std::abs(cells[static_cast<std::size_t>(y) * side + x] - exact) / exact;
          worstCell = std::max(worstCell, rel);
          ASSERT_LE(rel, 8 * kUlp) << "F " << f << " K " << k << " cell " << x << "," << y;
        }
      for (int j = 0; j < f; ++j)
        for (int i = 0; i < f; ++i) {
          // Summed in float in the shader's order (rows, then cells): rounding of at most
          // (K^2 - 1) additions on top of each cell's own error.
          float sum = 0;
          for (int v = 0; v < k; ++v)
            for (int u = 0; u < k; ++u) sum += cells[static_cast<std::size_t>(j * k + v) * side + i * k + u];
          const double exact = cube::texelSolidAngle(i, j, f);
          const double rel = std::abs(sum - exact) / exact;
          worstTexel = std::max(worstTexel, rel);
          ASSERT_LE(rel, (8 + 0.5 * (k * k - 1)) * kUlp) << "F " << f << " K " << k << " texel " << i << "," << j;
        }
    }
  std::printf("worst relative error: a cell %.3g, a texel's K x K sum %.3g\n", worstCell, worstTexel);
}
