#include "measured/tabulate.hpp"

#include <algorithm>
#include <cmath>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "measured/merl_table.hpp"

namespace ibl::measured {

std::vector<float> tabulateMerl(const brdf::CompiledBrdf& brdf, int sub) {
  if (sub < 1 || sub > 16) throw ToolError("", "--supersample must be 1 to 16", kExitUsage);
  const gl::ShaderProgram program = brdf::buildProgram(brdf.displayName, brdf.library, "measured/tabulate_merl.frag");
  const int rows = kMerlThetaH * kMerlThetaD;
  gl::FloatRenderTarget target(kMerlPhiD, rows);
  program.use();
  brdf::setParameterUniforms(program, brdf.parameters);
  const brdf::UploadedBrdfTextures textures = brdf::uploadBrdfTextures(brdf.uploadTextures);
  textures.bind(program);
  glUniform1i(program.uniform("ibl_uSub"), sub);
  glUniform1i(program.uniform("ibl_uRows"), rows);
  glDisable(GL_BLEND);
  target.bind();
  gl::FullscreenTriangle().draw();
  gl::checkGlError("tabulating the BRDF");
  const std::vector<float> px = target.readRgba();
  std::vector<float> rgb(kMerlCells * 3);
  for (std::size_t k = 0; k < kMerlCells; ++k) {  // readback row r = theta_h * 90 + theta_d: the cell order
    const bool missing = px[4 * k + 3] == 0;
    for (int c = 0; c < 3; ++c) {
      const float v = px[4 * k + c];
      if (!missing && (!std::isfinite(v) || v < 0))
        throw ToolError(brdf.displayName, "BRDF value " + std::to_string(v) + " in MERL cell " + std::to_string(k) +
                                              " (theta_h " + std::to_string(k / (kMerlThetaD * kMerlPhiD)) +
                                              ", theta_d " + std::to_string(k / kMerlPhiD % kMerlThetaD) + ", phi_d " +
                                              std::to_string(k % kMerlPhiD) +
                                              "): a table needs finite, non-negative values");
      rgb[k * 3 + c] = missing ? -1.0f : v;
    }
  }
  return rgb;
}

std::vector<float> tabulateMit(const brdf::CompiledBrdf& brdf, const MitDims& d, int sub) {
  if (sub < 1 || sub > 8) throw ToolError("", "--supersample must be 1 to 8 for the MIT layout", kExitUsage);
  const int width = d.phiIn * d.phiDiff, rows = d.thetaIn * d.thetaOut;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (width > maxSize)
    throw ToolError("", "--mit-dims: phi_in x phi_diff = " + std::to_string(width) + " exceeds the driver's " +
                            std::to_string(maxSize));
  const gl::ShaderProgram program = brdf::buildProgram(brdf.displayName, brdf.library, "measured/tabulate_mit.frag");
  const int band = std::max(1, std::min(rows, (1 << 22) / width));  // at most 4M cells (64 MB) per draw
  std::vector<float> rgb(d.cells() * 3);
  program.use();
  brdf::setParameterUniforms(program, brdf.parameters);
  glUniform1i(program.uniform("ibl_uSub"), sub);
  glUniform4i(program.uniform("ibl_uDims"), d.thetaIn, d.thetaOut, d.phiDiff, d.phiIn);
  glDisable(GL_BLEND);
  for (int first = 0; first < rows; first += band) {
    const int h = std::min(band, rows - first);
    gl::FloatRenderTarget target(width, h);
    program.use();
    glUniform1i(program.uniform("ibl_uRows"), h);
    glUniform1i(program.uniform("ibl_uFirstRow"), first);
    target.bind();
    gl::FullscreenTriangle().draw();
    gl::checkGlError("tabulating the BRDF");
    const std::vector<float> px = target.readRgba();
    // Readback row r is table row first + r; x = phi_in + bins(phi_in) * phi_diff.
    for (int r = 0; r < h; ++r) {
      const int ti = (first + r) / d.thetaOut, to = (first + r) % d.thetaOut;
      for (int x = 0; x < width; ++x) {
        const std::size_t k = mitCell(d, ti, to, x / d.phiIn, x % d.phiIn);
        for (int c = 0; c < 3; ++c) {
          const float v = px[(std::size_t(r) * width + x) * 4 + c];
          if (!std::isfinite(v) || v < 0)
            throw ToolError(brdf.displayName, "BRDF value " + std::to_string(v) + " in MIT cell " + std::to_string(k) +
                                                  ": a table needs finite, non-negative values");
          rgb[k * 3 + c] = v;
        }
      }
    }
  }
  return rgb;
}

}  // namespace ibl::measured
