#include "measured/tabulate.hpp"

#include <cmath>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "measured/merl_table.hpp"

namespace ibl::measured {

std::vector<float> tabulateMerl(const brdf::CompiledBrdf& brdf, int sub) {
  if (sub < 1 || sub > 16) throw ToolError("", "--supersample must be 1 to 16");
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

}  // namespace ibl::measured
