#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "gl/split_passes.hpp"
#include "gl/texture_upload.hpp"
#include "render/convolution_renderer.hpp"
#include "render/mis_allocation.hpp"
#include "render/radiance_cube.hpp"
#include "render/render_program.hpp"
#include "render/sobol_list_draws.hpp"

namespace ibl::render {

namespace {

constexpr int kCubeUnit = 0;
constexpr int kEnvTableUnit = 1;
constexpr int kGBufferUnit = 2;  // 2, 3, 4
constexpr int kEnvListUnit = 5;  // 5, 6

// The sums a Monte Carlo target holds: sum and moments, and with four attachments
// (two-sample mis) each technique's own sum and squares.
Accumulation readAccumulation(const gl::FloatRenderTarget& target, Image background) {
  Accumulation a;
  a.sum = target.readImage(0);
  a.moments = target.readImage(1);
  a.background = std::move(background);
  if (target.attachments() == 4) {
    a.envSum = target.readImage(2);
    a.brdfSquares = target.readImage(3);
  }
  return a;
}

}  // namespace

glm::vec3 directionalLightDirection(const RenderSettings& settings) {
  const auto& d = settings.lightDirection;
  return glm::vec3(glm::normalize(glm::dvec3(d[0], d[1], d[2])));
}

Renderer::Renderer(const CubeMap& cube, const EnvDistribution* dist)
    : cube_(uploadRadianceCube(cube, dist)), cubeMap_(cube) {
  if (dist) envTable_.emplace(*dist);
  envTableCompensated_ = dist && dist->info.misCompensated;
}

void Renderer::setMesh(const mesh::TriangleMesh& mesh, const RenderSettings& settings) {
  mesh_.emplace(mesh);
  meshCone_ = meshNormalCone(mesh, settings);
}

void Renderer::bindModeInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                              const RenderSettings& settings) const {
  program.use();
  setFrameUniforms(program, settings, kCubeUnit);
  if (usesMesh(settings)) mesh_->bind(program, kGBufferUnit);
  brdf::setParameterUniforms(program, brdf.parameters);
  glUniform1ui(program.uniform("ibl_uSeed"), settings.seed);
  glUniform1i(program.uniform("ibl_uPassSamples"), settings.samples);
  if (usesEnvDistribution(settings.mode)) {
    // The modes take their environment samples from the list; the table is bound only for a
    // program that reads it (bench/render_ceiling.sh's steps), its face size for pdfEnv.
    if (program.uniform("ibl_uEnvTable") >= 0) envTable_->bind(program, kEnvTableUnit);
    envTable_->setShapeUniforms(program);
    envSampleList(settings).bind(program, kEnvListUnit);
  }
  if (settings.mode == Mode::Directional) {
    const glm::vec3 d = directionalLightDirection(settings);
    const float e = static_cast<float>(settings.lightIrradiance);
    glUniform3f(program.uniform("ibl_uLightDirection"), d.x, d.y, d.z);
    glUniform3f(program.uniform("ibl_uLightIrradiance"), e, e, e);
  }
  if (settings.mode == Mode::Mis) {
    // c_t = n_t / N from the actual counts (two-sample), or the probabilities (one-sample).
    double envShare = settings.misEnvFraction;
    if (settings.misSampling == MisSampling::TwoSample) {
      const int envSamples = misEnvSamples(settings, envTableCompensated_);
      glUniform1i(program.uniform("ibl_uEnvSamples"), envSamples);
      envShare = static_cast<double>(envSamples) / settings.samples;
    }
    glUniform1f(program.uniform("ibl_uEnvShare"), static_cast<float>(envShare));
    glUniform1f(program.uniform("ibl_uBrdfShare"), static_cast<float>(1.0 - envShare));
  }
}

const EnvSampleList& Renderer::envSampleList(const RenderSettings& settings) const {
  if (!envList_ || envList_->size() != settings.envListSize) envList_.emplace(settings.envListSize);
  return *envList_;
}

int Renderer::drawSamples(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program, int iterations,
                          const RenderSettings& settings, std::uint32_t pass, bool clear) const {
  const bool listed = usesEnvDistribution(settings.mode);
  gl::SplitOptions options;
  options.firstUniform = "ibl_uFirst";
  options.countUniform = "ibl_uCount";
  options.clear = clear;
  // A pixel takes at most one list entry per iteration: draws of at most M iterations
  // never take an entry twice.
  if (listed) options.budget = std::min(options.budget, envSampleList(settings).maxSamplesPerDraw());
  const GLint passLoc = program.uniform("ibl_uPass");
  if (listed && settings.sampler == Sampler::Sobol) {
    // Each draw reads the list of the sequence block that holds its environment samples.
    const EnvSampleList& list = envSampleList(settings);
    const bool twoSample = settings.mode == Mode::Mis && settings.misSampling == MisSampling::TwoSample;
    const int envPerPass = twoSample ? misEnvSamples(settings, envTableCompensated_) : settings.samples;
    int draws = 0;
    for (const SobolListDraw& d : sobolListDraws(iterations, options.budget, envPerPass, pass, list.size())) {
      gl::SplitOptions one = options;
      one.clear = clear && draws == 0;
      one.budget = d.range.count;
      draws += gl::drawSplit(target, program, d.range.count, one, [&](const gl::IterationRange&) {
        list.drawSobolBlock(*envTable_, kCubeUnit, kEnvTableUnit, settings, d.listBase);
        target.bind();
        program.use();
        glEnable(GL_BLEND);
        glUniform1i(program.uniform("ibl_uFirst"), d.range.first);
        glUniform1ui(passLoc, pass);
      });
    }
    return draws;
  }
  return gl::drawSplit(target, program, iterations, options, [&](const gl::IterationRange& r) {
    if (listed) {
      // A fresh list for every draw, keyed by (seed, pass, draw), then back to the draw's state.
      envSampleList(settings).draw(*envTable_, kCubeUnit, kEnvTableUnit, settings, pass,
                                   static_cast<std::uint32_t>(r.first));
      target.bind();
      program.use();
      glEnable(GL_BLEND);
    }
    glUniform1ui(passLoc, pass);
  });
}

MisChoice Renderer::probeMisEnvFraction(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                        const RenderSettings& settings) const {
  RenderSettings p = misProbeSettings(settings);
  if (usesMesh(p)) mesh_->rasterise(p);
  gl::FloatRenderTarget target(p.width, p.height, 4);
  std::vector<double> relativeVariance;
  for (const double fraction : misProbeFractions()) {
    p.misEnvFraction = fraction;
    bindModeInputs(program, brdf, p);
    drawSamples(target, program, p.samples, p, 0u, true);
    relativeVariance.push_back(misProbeRelativeVariance(readAccumulation(target, Image(p.width, p.height, 4))));
  }
  return chooseMisEnvFraction(relativeVariance, kMisSampleCost);
}

RenderRun Renderer::render(const brdf::CompiledBrdf& brdf, const RenderSettings& requested,
                           const PassObserver& observer) const {
  validate(requested);
  checkMisAllocation(requested, envTableCompensated_);
  if (usesEnvDistribution(requested.mode) && !envTable_)
    throw ToolError("", "the " + modeName(requested.mode) + " mode needs an environment distribution");
  if (usesMesh(requested) && !mesh_) throw ToolError(requested.mesh, "no mesh was loaded for this render");
  RenderRun run;
  RenderSettings settings = requested;
  glActiveTexture(GL_TEXTURE0 + kCubeUnit);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
  // The mode's program and the BRDF's own textures, from here to the last pass (the probe uses them too);
  // the convolution builds its own.
  std::optional<gl::ShaderProgram> program;
  std::optional<brdf::UploadedBrdfTextures> brdfTextures;
  if (settings.mode != Mode::Convolution) {
    program.emplace(buildModeProgram(brdf, settings));
    brdfTextures.emplace(brdf::uploadBrdfTextures(brdf.uploadTextures));
    program->use();
    brdfTextures->bind(*program);
  }
  if (settings.mode == Mode::Mis && settings.misEnvFractionAuto) {
    // Inside the render seconds: the probe is part of what this render costs.
    glFinish();
    const auto probeStart = std::chrono::steady_clock::now();
    const MisChoice choice = probeMisEnvFraction(*program, brdf, settings);
    glFinish();
    run.mis.probeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - probeStart).count();
    run.mis.probe = choice.report();
    settings.misEnvFraction = choice.fraction;
  }
  run.mis.envFraction = settings.misEnvFraction;
  if (usesMesh(settings)) mesh_->rasterise(settings);
  const gl::ShaderProgram backgroundProgram = buildBackgroundProgram(settings);
  gl::FloatRenderTarget background(settings.width, settings.height);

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
  const bool twoSampleMis = settings.mode == Mode::Mis && settings.misSampling == MisSampling::TwoSample;
  gl::FloatRenderTarget target(settings.width, settings.height, twoSampleMis ? 4 : 2);
  const auto read = [&] { return readAccumulation(target, backgroundImage); };
  bindModeInputs(*program, brdf, settings);
  // One loop iteration per sample (two-sample mis: the n_env environment samples,
  // then the BRDF samples); the directional mode is deterministic and evaluates once per pass.
  const int iterations = settings.mode == Mode::Directional ? 1 : settings.samples;

  double observerSeconds = 0;  // left out of the render seconds
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < settings.passes; ++pass) {
    run.draws += drawSamples(target, *program, iterations, settings, static_cast<std::uint32_t>(pass), pass == 0);
    run.passesDone = pass + 1;
    if (observer) {
      glFinish();
      const auto now = std::chrono::steady_clock::now();
      const double seconds = std::chrono::duration<double>(now - start).count() - observerSeconds;
      const long long spp =
          static_cast<long long>(settings.mode == Mode::Directional ? 1 : settings.samples) * run.passesDone;
      const bool more = observer({run.passesDone, spp, seconds + run.mis.probeSeconds, read});
      observerSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
      program->use();  // the observer may have drawn or read
      if (!more) break;
    }
  }
  glFinish();
  run.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
                      observerSeconds + run.mis.probeSeconds;
  run.accumulation = read();
  return run;
}

}  // namespace ibl::render
