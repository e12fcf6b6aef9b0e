#include "render/lobe_probe.hpp"

#include <algorithm>
#include <cmath>

#include "brdf/assembly.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"

namespace ibl::render {

namespace {

constexpr int kGrid = 256;  // samples per view: kGrid^2
constexpr double kViewDegrees[] = {0.0, 45.0, 75.0};

}  // namespace

LobeWidth measureLobeWidth(const brdf::CompiledBrdf& brdf) {
  const gl::ShaderProgram program = brdf::buildProgram(brdf.displayName, brdf.library, "render/lib/lobe_probe.frag");
  gl::FloatRenderTarget target(kGrid, kGrid);
  program.use();
  brdf::setParameterUniforms(program, brdf.parameters);
  const brdf::UploadedBrdfTextures textures = brdf::uploadBrdfTextures(brdf.uploadTextures);
  textures.bind(program);
  glUniform2i(program.uniform("ibl_uProbeGrid"), kGrid, kGrid);
  LobeWidth lobe;
  lobe.effectiveSolidAngle = 4 * M_PI;
  for (double deg : kViewDegrees) {
    const double t = deg * M_PI / 180;
    glUniform3f(program.uniform("ibl_uProbeView"), static_cast<float>(std::sin(t)), 0.0f,
                static_cast<float>(std::cos(t)));
    target.clear();
    target.bind();
    program.use();
    gl::FullscreenTriangle().draw();
    gl::checkGlError("drawing the lobe probe");
    const std::vector<float> px = target.readRgba();
    double g = 0, g2 = 0;
    for (std::size_t k = 0; k < px.size(); k += 4) {
      g += px[k];
      g2 += px[k + 1];
    }
    const double n = static_cast<double>(kGrid) * kGrid;
    if (g2 > 0) lobe.effectiveSolidAngle = std::min(lobe.effectiveSolidAngle, (g / n) * (g / n) / (g2 / n));
  }
  lobe.width = std::sqrt(lobe.effectiveSolidAngle);
  return lobe;
}

int autoDefinition(const LobeWidth& lobe, int faceSize) {
  const double k = std::ceil(kCellsPerLobe * (2.0 / faceSize) / lobe.width - 1e-9);
  return std::max(1, static_cast<int>(k));
}

}  // namespace ibl::render
