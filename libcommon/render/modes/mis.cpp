#include "render/modes/mis.hpp"

#include <chrono>

#include <CLI/CLI.hpp>

#include "render/metadata_text.hpp"
#include "render/modes/env_is.hpp"
#include "render/montecarlo/mis_allocation.hpp"

namespace ibl::render {

void MisMode::addOptions(CLI::App& app, RenderSettings&, ModeOptionText& text) const {
  CLI::Option_group* group = app.add_option_group("mis", "the mis mode's techniques and allocation");
  group->add_option("--mis-heuristic", text["--mis-heuristic"] = "balance", "balance or power")->capture_default_str();
  group->add_option("--mis-sampling", text["--mis-sampling"] = "two-sample", "two-sample or one-sample")
      ->capture_default_str();
  group
      ->add_option("--mis-env-fraction", text["--mis-env-fraction"] = "0.5",
                   "mis: share of the samples drawn from the environment, F in [0, 1], or auto (a short probe "
                   "picks F per BRDF)")
      ->capture_default_str();
}

void MisMode::readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& s) const {
  s.heuristic = parseHeuristic(text.at("--mis-heuristic"));
  s.misSampling = parseMisSampling(text.at("--mis-sampling"));
  parseMisEnvFraction(text.at("--mis-env-fraction"), s);
  if (s.mode != Mode::Mis) refuseOptions(app, {"--mis-env-fraction", "--mis-heuristic", "--mis-sampling"}, "mis mode");
}

std::string MisMode::defines(const RenderSettings& s) const {
  std::string defines;
  if (s.heuristic == MisHeuristic::Power) defines += "#define IBL_MIS_POWER 1\n";
  if (s.misSampling == MisSampling::OneSample) defines += "#define IBL_MIS_ONE_SAMPLE 1\n";
  return defines;
}

int MisMode::attachments(const RenderSettings& s) const {
  return s.misSampling == MisSampling::TwoSample ? 4 : 2;
}

int MisMode::envSamplesPerPass(const RenderSettings& s, bool compensatedTable) const {
  return s.misSampling == MisSampling::TwoSample ? misEnvSamples(s, compensatedTable) : s.samples;
}

void MisMode::bindModeUniforms(const gl::ShaderProgram& program, const RenderSettings& s,
                               const MonteCarloInputs& inputs) const {
  // c_t = n_t / N from the actual counts (two-sample), or the probabilities (one-sample).
  double envShare = s.misEnvFraction;
  if (s.misSampling == MisSampling::TwoSample) {
    const int envSamples = misEnvSamples(s, inputs.envTableCompensated);
    glUniform1i(program.uniform("ibl_uEnvSamples"), envSamples);
    envShare = static_cast<double>(envSamples) / s.samples;
  }
  glUniform1f(program.uniform("ibl_uEnvShare"), static_cast<float>(envShare));
  glUniform1f(program.uniform("ibl_uBrdfShare"), static_cast<float>(1.0 - envShare));
}

void MisMode::prepare(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf, const MonteCarloInputs& inputs,
                      RenderSettings& settings, RenderRun& run) const {
  if (settings.misEnvFractionAuto) {
    // Inside the render seconds: the probe is part of what this render costs.
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    RenderSettings p = misProbeSettings(settings);
    if (inputs.mesh) inputs.mesh->rasterise(p);
    gl::FloatRenderTarget target(p.width, p.height, 4);
    std::vector<double> relativeVariance;
    for (const double fraction : misProbeFractions()) {
      p.misEnvFraction = fraction;
      bindInputs(program, brdf, p, inputs);
      drawSamples(target, program, p.samples, envSamplesPerPass(p, inputs.envTableCompensated), p, 0u, true, inputs);
      relativeVariance.push_back(misProbeRelativeVariance(readAccumulation(target, Image(p.width, p.height, 4))));
    }
    const MisChoice choice = chooseMisEnvFraction(relativeVariance, kMisSampleCost);
    glFinish();
    run.mis.probeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.mis.probe = choice.report();
    settings.misEnvFraction = choice.fraction;
  }
  run.mis.envFraction = settings.misEnvFraction;
}

void MisMode::writeMetadata(Metadata& m, const RenderSettings& s, const RunFacts& f) const {
  writeEnvListMetadata(m, s);
  m["brdfibl:misHeuristic"] = heuristicName(s.heuristic);
  m["brdfibl:misSampling"] = misSamplingName(s.misSampling);
  m["brdfibl:misAllocation"] = s.misEnvFractionAuto ? "auto" : "fixed";
  // Fixed: the settings say F. Auto: the probe's choice, known to the finished run only.
  const bool fractionKnown = !s.misEnvFractionAuto || f.misKnown;
  RenderSettings used = s;
  if (f.misKnown) used.misEnvFraction = f.mis.envFraction;
  m["brdfibl:misEnvFraction"] = fractionKnown ? metadataNumber(used.misEnvFraction) : "auto";
  if (s.misSampling == MisSampling::TwoSample && fractionKnown)
    m["brdfibl:misEnvSamplesPerPass"] = std::to_string(misEnvSamples(used, f.envTableCompensated));
  if (f.misKnown && !f.mis.probe.empty()) {
    m["brdfibl:misProbe"] = f.mis.probe;
    m["brdfibl:misCostModel"] = kMisSampleCost.report();
    m["brdfibl:misProbeSeconds"] = metadataNumber(f.mis.probeSeconds);
  }
}

RenderRun MisMode::render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                          const PassObserver& observer) const {
  checkMisAllocation(settings, inputs.envTableCompensated);
  return MonteCarloMode::render(inputs, brdf, settings, observer);
}

}  // namespace ibl::render
