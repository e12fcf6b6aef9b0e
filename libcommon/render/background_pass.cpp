#include "render/background_pass.hpp"

#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "render/render_program.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

Image drawBackground(const RenderSettings& settings, MeshGBuffer* mesh) {
  if (mesh) mesh->rasterise(settings);
  const gl::ShaderProgram program = buildBackgroundProgram(settings);
  gl::FloatRenderTarget background(settings.width, settings.height);
  background.clear();
  background.bind();
  program.use();
  setFrameUniforms(program, settings, kCubeUnit);
  if (mesh) mesh->bind(program, kGBufferUnit);
  gl::FullscreenTriangle().draw();
  gl::checkGlError("drawing the background");
  return background.readImage();
}

}  // namespace ibl::render
