#include "gl/loop_probe.hpp"

#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"

namespace ibl::gl {

LoopProbeResult probeLoopLimit(int iterations) {
  const ShaderProgram program = loadProgram(kFullscreenVertexShader, "gl/loop_probe.frag");
  const FloatRenderTarget target(1, 1);
  const FullscreenTriangle triangle;
  target.clear();
  program.use();
  glUniform1i(program.requireUniform("uIterations"), iterations);
  triangle.draw();
  const auto rgba = target.readRgba();
  return {iterations, static_cast<int>(rgba[0]), static_cast<int>(rgba[1])};
}

}  // namespace ibl::gl
