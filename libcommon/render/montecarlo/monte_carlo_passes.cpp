#include "render/montecarlo/monte_carlo_passes.hpp"

#include <algorithm>
#include <optional>

#include "brdf/assembly.hpp"
#include "gl/split_passes.hpp"
#include "render/montecarlo/sobol_list_draws.hpp"
#include "render/pass_clock.hpp"
#include "render/render_program.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

void bindMonteCarloInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                          const RenderSettings& settings, const MonteCarloInputs& inputs) {
  program.use();
  setFrameUniforms(program, settings, kCubeUnit);
  if (inputs.mesh) inputs.mesh->bind(program, kGBufferUnit);
  brdf::setParameterUniforms(program, brdf.parameters);
  glUniform1ui(program.uniform("ibl_uSeed"), settings.seed);
  glUniform1i(program.uniform("ibl_uPassSamples"), settings.samples);
  if (inputs.envTable) {
    // The modes take their environment samples from the list; the table is bound only for a
    // program that reads it (mis's probes, which draw their own; bench/render_ceiling.sh's
    // steps), its face size for pdfEnv.
    if (program.uniform("ibl_uEnvTable") >= 0) inputs.envTable->bind(program, kEnvTableUnit);
    inputs.envTable->setShapeUniforms(program);
  }
  if (inputs.envList) inputs.envList->get(settings.envListSize).bind(program, kEnvListUnit);
}

void readyMonteCarloDraw(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                         const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                         const MonteCarloInputs& inputs) {
  program.use();
  brdfTextures.bind(program);
  if (inputs.mesh) inputs.mesh->rasterise(settings);
  bindMonteCarloInputs(program, brdf, settings, inputs);
}

void warmOnOnePixel(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                    const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                    const MonteCarloInputs& inputs, int attachments, int samples, int envPerPass,
                    const std::function<void()>& bindExtra) {
  RenderSettings pixel = settings;
  pixel.width = pixel.height = 1;
  pixel.samples = samples;
  pixel.passes = 1;
  readyMonteCarloDraw(program, brdf, brdfTextures, pixel, inputs);
  if (bindExtra) bindExtra();
  const gl::FloatRenderTarget target(1, 1, attachments);
  drawSamples(target, program, samples, envPerPass, pixel, 0u, true, inputs);
  glFinish();
}

int drawSamples(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program, int iterations, int envPerPass,
                const RenderSettings& settings, std::uint32_t pass, bool clear, const MonteCarloInputs& inputs,
                std::optional<std::uint32_t>* listHolds) {
  gl::SplitOptions options;
  options.firstUniform = "ibl_uFirst";
  options.countUniform = "ibl_uCount";
  options.clear = clear;
  const EnvSampleList* list = inputs.envList ? &inputs.envList->get(settings.envListSize) : nullptr;
  // A pixel takes at most one list entry per iteration: draws of at most M iterations
  // never take an entry twice.
  if (list) options.budget = std::min(options.budget, list->maxSamplesPerDraw());
  const GLint passLoc = program.uniform("ibl_uPass");
  if (list && settings.sampler == Sampler::Sobol) {
    // Each draw reads the list of the sequence block that holds its environment samples.
    int draws = 0;
    for (const SobolListDraw& d : sobolListDraws(iterations, options.budget, envPerPass, pass, list->size())) {
      gl::SplitOptions one = options;
      one.clear = clear && draws == 0;
      one.budget = d.range.count;
      draws += gl::drawSplit(target, program, d.range.count, one, [&](const gl::IterationRange&) {
        if (!listHolds || *listHolds != d.listBase) {
          list->drawSobolBlock(*inputs.envTable, inputs.envList->walk(), kCubeUnit, kEnvTableUnit, kEnvWalkUnit,
                               settings, d.listBase);
          if (listHolds) *listHolds = d.listBase;
        }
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
    if (list) {
      // A fresh list for every draw, keyed by (seed, pass, draw), then back to the draw's state.
      list->draw(*inputs.envTable, kCubeUnit, kEnvTableUnit, kEnvWalkUnit, settings, pass,
                 static_cast<std::uint32_t>(r.first));
      target.bind();
      program.use();
      glEnable(GL_BLEND);
    }
    glUniform1ui(passLoc, pass);
  });
}

Accumulation readAccumulation(const gl::FloatRenderTarget& target, Image background, const SampleShifts* shifts) {
  Accumulation a;
  if (shifts) {
    a.shift = shifts->shift;
    a.shiftBrdf = shifts->shiftBrdf;
  }
  a.sum = target.readImage(0);
  a.moments = target.readImage(1);
  a.background = std::move(background);
  if (target.attachments() == 4) {
    a.envSum = target.readImage(2);
    a.brdfSquares = target.readImage(3);
  }
  return a;
}

RenderRun runMonteCarloPasses(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program,
                              const RenderSettings& settings, int samplesPerPass, int envPerPass,
                              const MonteCarloInputs& inputs, const Image& background, double extraSeconds,
                              const PassObserver& observer) {
  RenderRun run;
  PassClock clock;
  // The squares' per-pixel shifts (shaders/render/lib/accumulate.glsl): each technique's first
  // sample of pass 0, drawn unshifted into targets of their own (not counted as the render's
  // draws), then read by every pass and by resolve. Two-sample mis draws its first BRDF sample,
  // iteration envPerPass, apart; its environment loop is empty there.
  const gl::FloatRenderTarget first(target.width(), target.height(), target.attachments());
  // The sobol list's block, kept from draw to draw of this render (the observer draws no lists).
  std::optional<std::uint32_t> listHolds;
  drawSamples(first, program, 1, envPerPass, settings, 0u, true, inputs, &listHolds);
  const bool twoKinds = target.attachments() == 4 && envPerPass > 0 && envPerPass < samplesPerPass;
  std::optional<gl::FloatRenderTarget> brdf;
  if (twoKinds) {
    brdf.emplace(target.width(), target.height(), target.attachments());
    gl::SplitOptions one;
    one.firstUniform = "ibl_uFirst";
    one.countUniform = "ibl_uCount";
    gl::drawSplit(*brdf, program, 1, one, [&](const gl::IterationRange&) {
      glUniform1i(program.uniform("ibl_uFirst"), envPerPass);
      glUniform1ui(program.uniform("ibl_uPass"), 0u);
    });
  }
  const gl::FloatRenderTarget& brdfShift = brdf ? *brdf : first;
  const SampleShifts shifts{first.readImage(0), brdfShift.readImage(0)};
  glActiveTexture(GL_TEXTURE0 + kShiftUnit);
  glBindTexture(GL_TEXTURE_2D, first.texture(0));
  glActiveTexture(GL_TEXTURE0 + kShiftUnit + 1);
  glBindTexture(GL_TEXTURE_2D, brdfShift.texture(0));
  glActiveTexture(GL_TEXTURE0);
  program.use();
  glUniform1i(program.uniform("ibl_uShifted"), 1);
  const auto read = [&] { return readAccumulation(target, background, &shifts); };
  for (int pass = 0; pass < settings.passes; ++pass) {
    run.draws += drawSamples(target, program, samplesPerPass, envPerPass, settings, static_cast<std::uint32_t>(pass),
                             pass == 0, inputs, &listHolds);
    run.passesDone = pass + 1;
    if (observer) {
      const bool more = clock.observe(observer, run.passesDone, static_cast<long long>(samplesPerPass) * run.passesDone,
                                      extraSeconds, read);
      program.use();  // the observer may have drawn or read
      if (!more) break;
    }
  }
  run.renderSeconds = clock.seconds() + extraSeconds;
  run.accumulation = read();
  return run;
}

}  // namespace ibl::render
