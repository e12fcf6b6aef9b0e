#include "render/renderer.hpp"

#include <chrono>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "gl/split_passes.hpp"
#include "gl/texture_upload.hpp"
#include "render/convolution_renderer.hpp"
#include "render/render_program.hpp"

namespace ibl::render {

namespace {

constexpr int kCubeUnit = 0;
constexpr int kEnvTableUnit = 1;

// The cube as a texture the shaders can read .rgb from (a grey map replicated).
gl::Texture uploadRgb(const CubeMap& cube) {
  if (cube.channels >= 3) return gl::createFloatCubeTexture(cube);
  CubeMap rgb(cube.faceSize, 3);
  for (int f = 0; f < cube::kFaces; ++f)
    for (std::size_t k = 0; k < static_cast<std::size_t>(cube.faceSize) * cube.faceSize; ++k)
      for (int c = 0; c < 3; ++c) rgb.faces[f][k * 3 + c] = cube.faces[f][k * cube.channels];
  return gl::createFloatCubeTexture(rgb);
}

}  // namespace

glm::vec3 directionalLightDirection() {
  return glm::normalize(glm::vec3(1.0f, 1.0f, 1.0f));
}

Renderer::Renderer(const CubeMap& cube, const EnvDistribution* dist) : cube_(uploadRgb(cube)), cubeMap_(cube) {
  if (dist) envTable_.emplace(*dist);
}

RenderRun Renderer::render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                           const PassObserver& observer) const {
  validate(settings);
  if (usesEnvDistribution(settings.mode) && !envTable_)
    throw ToolError("", "the " + modeName(settings.mode) + " mode needs an environment distribution");
  const gl::ShaderProgram backgroundProgram = buildBackgroundProgram(settings);
  gl::FloatRenderTarget background(settings.width, settings.height);

  glActiveTexture(GL_TEXTURE0 + kCubeUnit);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
  background.clear();
  background.bind();
  backgroundProgram.use();
  setFrameUniforms(backgroundProgram, settings, kCubeUnit);
  gl::FullscreenTriangle().draw();
  gl::checkGlError("drawing the background");
  const Image backgroundImage = background.readImage();
  if (settings.mode == Mode::Convolution) {
    ConvolutionContext context{cubeMap_, backgroundImage, glRenderer_.find("llvmpipe") != std::string::npos};
    return renderConvolution(context, brdf, settings, observer);
  }
  const gl::ShaderProgram program = buildModeProgram(brdf, settings);
  gl::FloatRenderTarget target(settings.width, settings.height, 2);
  const int samplesPerUnit = settings.mode == Mode::Directional ? 1 : samplesPerIteration(settings);
  const auto read = [&] {
    Accumulation a;
    a.sum = target.readImage(0);
    a.moments = target.readImage(1);
    a.background = backgroundImage;
    a.samplesPerUnit = samplesPerUnit;
    return a;
  };
  program.use();
  setFrameUniforms(program, settings, kCubeUnit);
  brdf::setParameterUniforms(program, brdf.parameters);
  const brdf::UploadedBrdfTextures brdfTextures = brdf::uploadBrdfTextures(brdf.uploadTextures);
  brdfTextures.bind(program);
  glUniform1ui(program.uniform("ibl_uSeed"), settings.seed);
  if (usesEnvDistribution(settings.mode)) envTable_->bind(program, kEnvTableUnit);
  if (settings.mode == Mode::Directional) {
    const glm::vec3 d = directionalLightDirection();
    glUniform3f(program.uniform("ibl_uLightDirection"), d.x, d.y, d.z);
    glUniform3f(program.uniform("ibl_uLightIrradiance"), kDirectionalIrradiance, kDirectionalIrradiance,
                kDirectionalIrradiance);
  }
  const GLint passLoc = program.uniform("ibl_uPass");
  // One loop iteration per sample (per pair for two-sample mis); the directional
  // mode is deterministic and evaluates once per pass.
  const int iterations = settings.mode == Mode::Directional ? 1 : settings.samples / samplesPerIteration(settings);

  RenderRun run;
  double observerSeconds = 0;  // left out of the render seconds
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < settings.passes; ++pass) {
    gl::SplitOptions options;
    options.firstUniform = "ibl_uFirst";
    options.countUniform = "ibl_uCount";
    options.clear = pass == 0;
    run.draws += gl::drawSplit(target, program, iterations, options,
                               [&](const gl::IterationRange&) { glUniform1ui(passLoc, static_cast<GLuint>(pass)); });
    run.passesDone = pass + 1;
    if (observer) {
      glFinish();
      const auto now = std::chrono::steady_clock::now();
      const double seconds = std::chrono::duration<double>(now - start).count() - observerSeconds;
      const long long spp =
          static_cast<long long>(settings.mode == Mode::Directional ? 1 : settings.samples) * run.passesDone;
      const bool more = observer({run.passesDone, spp, seconds, read});
      observerSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
      program.use();  // the observer may have drawn or read
      if (!more) break;
    }
  }
  glFinish();
  run.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - observerSeconds;
  run.accumulation = read();
  return run;
}

}  // namespace ibl::render
