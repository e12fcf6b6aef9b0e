#include "render/modes/monte_carlo_mode.hpp"

#include "brdf/brdf_textures.hpp"
#include "render/background_pass.hpp"
#include "render/render_program.hpp"

namespace ibl::render {

void MonteCarloMode::bindInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                const RenderSettings& settings, const MonteCarloInputs& inputs) const {
  bindMonteCarloInputs(program, brdf, settings, inputs);
  bindModeUniforms(program, settings, inputs);
}

RenderRun MonteCarloMode::render(const ModeInputs& in, const brdf::CompiledBrdf& brdf, const RenderSettings& requested,
                                 const PassObserver& observer) const {
  RenderSettings settings = requested;
  MonteCarloInputs inputs{in.envTable, in.envTableCompensated, usesEnvDistribution() ? &in.envList : nullptr, in.mesh};
  // The mode's program and the BRDF's own textures, from here to the last pass (the probe uses them too).
  const gl::ShaderProgram program = buildModeProgram(brdf, settings, defines(settings));
  const brdf::UploadedBrdfTextures brdfTextures = brdf::uploadBrdfTextures(brdf.uploadTextures);
  program.use();
  brdfTextures.bind(program);
  RenderRun prepared;
  const std::unique_ptr<PassResources> resources =
      prepare(PrepareInputs{program, brdf, brdfTextures, inputs}, settings, prepared);
  const Image background = drawBackground(settings, in.mesh);
  const gl::ShaderProgram& passes = resources && resources->passProgram() ? *resources->passProgram() : program;
  gl::FloatRenderTarget target(
      settings.width, settings.height,
      resources && resources->passAttachments() > 0 ? resources->passAttachments() : attachments(settings));
  if (&passes != &program) {
    passes.use();
    brdfTextures.bind(passes);
  }
  if (resources && !resources->passReadsEnvList()) inputs = withoutEnvList(inputs);
  bindInputs(passes, brdf, settings, inputs);
  if (resources) resources->bind(passes);
  RenderRun run = runMonteCarloPasses(target, passes, settings, samplesPerPass(settings),
                                      envSamplesPerPass(settings, inputs.envTableCompensated), inputs, background,
                                      prepared.mis.probeSeconds, observer);
  run.mis = std::move(prepared.mis);
  run.companions = std::move(prepared.companions);
  return run;
}

}  // namespace ibl::render
