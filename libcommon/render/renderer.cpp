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
constexpr int kGBufferUnit = 2;  // 2, 3, 4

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

glm::vec3 directionalLightDirection(const RenderSettings& settings) {
  const auto& d = settings.lightDirection;
  return glm::vec3(glm::normalize(glm::dvec3(d[0], d[1], d[2])));
}

Renderer::Renderer(const CubeMap& cube, const EnvDistribution* dist) : cube_(uploadRgb(cube)), cubeMap_(cube) {
  if (dist) envTable_.emplace(*dist);
}

void Renderer::setMesh(const mesh::TriangleMesh& mesh, const RenderSettings& settings) {
  mesh_.emplace(mesh);
  meshCone_ = meshNormalCone(mesh, settings);
}

RenderRun Renderer::render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                           const PassObserver& observer) const {
  validate(settings);
  if (usesEnvDistribution(settings.mode) && !envTable_)
    throw ToolError("", "the " + modeName(settings.mode) + " mode needs an environment distribution");
  if (usesMesh(settings) && !mesh_) throw ToolError(settings.mesh, "no mesh was loaded for this render");
  if (usesMesh(settings)) mesh_->rasterise(settings);
  const gl::ShaderProgram backgroundProgram = buildBackgroundProgram(settings);
  gl::FloatRenderTarget background(settings.width, settings.height);

  glActiveTexture(GL_TEXTURE0 + kCubeUnit);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
  background.clear();
  background.bind();
  backgroundProgram.use();
  setFrameUniforms(backgroundProgram, settings, kCubeUnit);
  if (usesMesh(settings)) mesh_->bind(backgroundProgram, kGBufferUnit);
  gl::FullscreenTriangle().draw();
  gl::checkGlError("drawing the background");
  const Image backgroundImage = background.readImage();
  if (settings.mode == Mode::Convolution) {
    ConvolutionContext context{cubeMap_, backgroundImage, glRenderer_.find("llvmpipe") != std::string::npos,
                               usesMesh(settings) ? &*mesh_ : nullptr, meshCone_};
    return renderConvolution(context, brdf, settings, observer);
  }
  const gl::ShaderProgram program = buildModeProgram(brdf, settings);
  const bool twoSampleMis = settings.mode == Mode::Mis && settings.misSampling == MisSampling::TwoSample;
  gl::FloatRenderTarget target(settings.width, settings.height, twoSampleMis ? 4 : 2);
  const auto read = [&] {
    Accumulation a;
    a.sum = target.readImage(0);
    a.moments = target.readImage(1);
    a.background = backgroundImage;
    if (twoSampleMis) {
      a.envSum = target.readImage(2);
      a.brdfSquares = target.readImage(3);
    }
    return a;
  };
  program.use();
  setFrameUniforms(program, settings, kCubeUnit);
  if (usesMesh(settings)) mesh_->bind(program, kGBufferUnit);
  brdf::setParameterUniforms(program, brdf.parameters);
  const brdf::UploadedBrdfTextures brdfTextures = brdf::uploadBrdfTextures(brdf.uploadTextures);
  brdfTextures.bind(program);
  glUniform1ui(program.uniform("ibl_uSeed"), settings.seed);
  if (usesEnvDistribution(settings.mode)) envTable_->bind(program, kEnvTableUnit);
  if (settings.mode == Mode::Directional) {
    const glm::vec3 d = directionalLightDirection(settings);
    const float e = static_cast<float>(settings.lightIrradiance);
    glUniform3f(program.uniform("ibl_uLightDirection"), d.x, d.y, d.z);
    glUniform3f(program.uniform("ibl_uLightIrradiance"), e, e, e);
  }
  // One loop iteration per sample; two-sample mis: ceil(N/2) iterations, each an
  // environment sample and the first floor(N/2) also a BRDF sample; the
  // directional mode is deterministic and evaluates once per pass.
  int iterations = settings.mode == Mode::Directional ? 1 : settings.samples;
  if (twoSampleMis) {
    const int brdfSamples = settings.samples / 2, envSamples = settings.samples - brdfSamples;
    iterations = envSamples;
    glUniform1i(program.uniform("ibl_uBrdfIterations"), brdfSamples);
    glUniform1f(program.uniform("ibl_uEnvShare"), static_cast<float>(envSamples) / settings.samples);
    glUniform1f(program.uniform("ibl_uBrdfShare"), static_cast<float>(brdfSamples) / settings.samples);
  }
  const GLint passLoc = program.uniform("ibl_uPass");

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
