#include "render/modes/mis.hpp"

#include <chrono>
#include <functional>
#include <optional>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/huge_page_arena.hpp"
#include "gl/texture_upload.hpp"
#include "render/metadata_text.hpp"
#include "render/modes/env_is.hpp"
#include "render/montecarlo/mis_allocation.hpp"
#include "render/montecarlo/mis_probe.hpp"
#include "render/render_program.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

namespace {

constexpr const char* kMisAllocationSuffix = ".mis-allocation.exr";

// Without --mis-env-fraction: per-pixel where it serves and pays (docs/mis.md, "The default"),
// the fixed half-and-half split elsewhere. Per-pixel needs two-sample mis and random numbers
// (validate), and pays where its probe draws at most 1/128 of the render's samples: with its
// probe counted, per-pixel beat F = 1/2 on every default scene from 1/64 (32 spp at 128 x 128,
// bench/mis_short.sh), though the probe is then up to 14% of a cheap render's time. 256 spp at
// 64 x 64, 64 at 128 x 128, 16 at 512 x 512.
constexpr double kPerPixelDefaultSampleRatio = 128;

void chooseDefaultAllocation(RenderSettings& s) {
  const RenderSettings probe = misPixelProbeSettings(s, 0);
  // In double: a long time-budgeted render's passes would overflow an integer product.
  const double probeSamples = static_cast<double>(probe.width) * probe.height * kMisPixelProbeSamples;
  const double renderSamples = static_cast<double>(s.width) * s.height * s.samples * s.passes;
  const bool perPixel = s.misSampling == MisSampling::TwoSample && s.sampler == Sampler::Random &&
                        probeSamples * kPerPixelDefaultSampleRatio <= renderSamples;
  s.misAllocation = perPixel ? MisAllocation::PerPixel : MisAllocation::Fixed;  // Fixed: F's default, 1/2
}

// The per-pixel probes' results the passes bind: n_env per pixel, the optimal weights' a_t, at
// the probes' resolution (1 / probeScale the render's); or, when every object pixel draws one
// technique, that technique's program.
class MisPassResources final : public PassResources {
 public:
  std::optional<gl::Texture> envCounts, alphaEnv, alphaBrdf;
  int probeScale = 1;
  struct SingleProgram {
    Mode mode;
    gl::ShaderProgram program;
  };
  std::optional<SingleProgram> single;
  const gl::ShaderProgram* passProgram() const override { return single ? &single->program : nullptr; }
  int passAttachments() const override { return single ? 2 : 0; }
  // The single program's mode says whether it reads lists (brdf-is's does not), as its own
  // render would.
  bool passReadsEnvList() const override { return !single || renderMode(single->mode).usesEnvDistribution(); }
  void bind(const gl::ShaderProgram& program) const override {
    const auto bindUnit = [&](const std::optional<gl::Texture>& t, int unit, const char* sampler) {
      if (!t) return;
      glActiveTexture(GL_TEXTURE0 + unit);
      glBindTexture(GL_TEXTURE_2D, t->id());
      glUniform1i(program.uniform(sampler), unit);
    };
    bindUnit(envCounts, kMisAllocationUnit, "ibl_uMisEnvCounts");
    bindUnit(alphaEnv, kMisAlphaEnvUnit, "ibl_uMisAlphaEnv");
    bindUnit(alphaBrdf, kMisAlphaBrdfUnit, "ibl_uMisAlphaBrdf");
    glActiveTexture(GL_TEXTURE0);
    if (envCounts || alphaEnv) glUniform1i(program.uniform("ibl_uMisProbeScale"), probeScale);
  }
};

// env-is or brdf-is when every object pixel of the allocation draws only that technique.
std::optional<Mode> singleTechnique(const MisPixelAllocation& a, const MisProbeImage& probe) {
  bool allEnv = true, allBrdf = true;
  for (std::size_t i = 0; i < probe.pixels.size(); ++i) {
    if (!(probe.pixels[i].samples > 0)) continue;
    allEnv &= a.envSamples[i] == a.samplesPerPass;
    allBrdf &= a.envSamples[i] == 0;
  }
  if (allBrdf) return Mode::BrdfIs;
  if (allEnv) return Mode::EnvIs;
  return std::nullopt;
}

gl::Texture rgbTexture(int width, int height, const std::vector<std::array<float, 3>>& values) {
  return gl::createFloatTexture2D(width, height, 3, values.front().data());
}

// The probes' working set: read-backs, probe pixels, window sums, per-pixel candidates (about
// 2 KB a probe pixel for both probes), with room to spare.
std::size_t misProbeScratchBytes(const RenderSettings& settings) {
  const RenderSettings p = misPixelProbeSettings(settings, 0);
  return static_cast<std::size_t>(p.width) * p.height * 2560 + (std::size_t(1) << 20);
}

// The per-pixel probe's outcome: the allocation, the probe's object mask, and the technique
// whose own program renders it when every object pixel draws that one alone.
struct PerPixelChoice {
  MisPixelAllocation allocation;
  std::vector<float> object;
  std::optional<Mode> single;
};

PerPixelChoice allocatePerPixel(const PrepareInputs& in, const RenderSettings& settings,
                                const gl::ShaderProgram& probeProgram, const MisSampleCost& cost,
                                std::pmr::memory_resource* scratch) {
  const MisProbeImage probe =
      runMisAllocationProbe(probeProgram, in.brdf, in.brdfTextures, settings, in.inputs, scratch);
  PerPixelChoice c{
      allocateMisPerPixel(probe, settings.samples, in.inputs.envTableCompensated, cost, 2, scratch), {}, std::nullopt};
  c.object.resize(probe.pixels.size());
  for (std::size_t i = 0; i < c.object.size(); ++i) c.object[i] = probe.pixels[i].samples > 0 ? 1.0f : 0.0f;
  // Every object pixel on one technique: mis's value is that technique's f / p_t from the same
  // random numbers (dimensions 1 and 2 as env-is and brdf-is take them), so its own program
  // renders the same estimate without mis's second technique's work and targets.
  c.single = singleTechnique(c.allocation, probe);
  return c;
}

// PATH.mis-allocation.exr: (n_env / N, n_brdf / N, 0, the probe's object mask) per render pixel.
Image allocationImage(const MisPixelAllocation& a, const std::vector<float>& object, const RenderSettings& settings) {
  const std::vector<int> counts = spreadToRender(a.envSamples, settings);
  const std::vector<float> objectAt = spreadToRender(object, settings);
  Image allocation(settings.width, settings.height, 4);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double share = static_cast<double>(counts[i]) / settings.samples;
    allocation.pixels[4 * i] = static_cast<float>(share);
    allocation.pixels[4 * i + 1] = static_cast<float>(1 - share);
    allocation.pixels[4 * i + 3] = objectAt[i];
  }
  allocation.metadata["brdfibl:content"] =
      "mis per-pixel allocation: share of environment samples (R), of BRDF samples (G) per pass, object (A)";
  return allocation;
}

// The passes' program where every object pixel draws one technique, built and drawn once into
// one pixel as the render's own program is (llvmpipe compiles at the first draw).
void prepareSingleProgram(const PrepareInputs& in, const RenderSettings& settings, Mode mode, MisPassResources& r) {
  RenderSettings s = settings;
  s.mode = mode;
  r.single.emplace(MisPassResources::SingleProgram{mode, buildModeProgram(in.brdf, s)});
  const MonteCarloInputs passInputs = r.passReadsEnvList() ? in.inputs : withoutEnvList(in.inputs);
  warmOnOnePixel(r.single->program, in.brdf, in.brdfTextures, s, passInputs, r.passAttachments(), 1,
                 mode == Mode::EnvIs ? 1 : 0);
}

// --mis-env-fraction auto: the image probe's F (render/montecarlo/mis_allocation).
MisChoice chooseImageFraction(const PrepareInputs& in, const RenderSettings& settings, const MisSampleCost& cost,
                              const std::function<void(const RenderSettings&)>& bind) {
  RenderSettings p = misProbeSettings(settings);
  if (in.inputs.mesh) in.inputs.mesh->rasterise(p);
  gl::FloatRenderTarget target(p.width, p.height, 4);
  std::vector<double> relativeVariance;
  for (const double fraction : misProbeFractions()) {
    p.misEnvFraction = fraction;
    bind(p);
    // One pass as the render's: squares about each pixel's first samples, so that huge,
    // near-equal samples keep their variance in float.
    const RenderRun probe =
        runMonteCarloPasses(target, in.program, p, p.samples, misEnvSamples(p, in.inputs.envTableCompensated),
                            in.inputs, Image(p.width, p.height, 4), 0.0, {});
    relativeVariance.push_back(misProbeRelativeVariance(probe.accumulation));
  }
  return chooseMisEnvFraction(relativeVariance, cost);
}

}  // namespace

void MisMode::addOptions(CLI::App& app, RenderSettings&, ModeOptionText& text) const {
  CLI::Option_group* group = app.add_option_group("mis", "the mis mode's techniques and allocation");
  group->add_option("--mis-heuristic", text["--mis-heuristic"] = "balance", "balance, power or optimal")
      ->capture_default_str();
  group->add_option("--mis-sampling", text["--mis-sampling"] = "two-sample", "two-sample or one-sample")
      ->capture_default_str();
  group->add_option("--mis-env-fraction", text["--mis-env-fraction"],
                    "mis: share of the samples drawn from the environment, F in [0, 1], auto (a short probe "
                    "picks F per BRDF) or per-pixel (a probe picks each pixel's split); default: per-pixel for "
                    "two-sample mis under --sampler random where its probe draws at most 1/128 of the render's "
                    "samples (256 spp at 64x64, 64 at 128x128, 16 at 512x512), 0.5 otherwise");
  group->add_option(
      "--mis-cost", text["--mis-cost"],
      "mis auto and per-pixel: C or brdf=C[,env-is=E][,brdf-is=B], costs per sample in environment "
      "samples of mis (default: the driver's in calibration/mis-cost.txt; bench/mis_cost.sh measures them)");
}

void MisMode::readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& s) const {
  s.heuristic = parseHeuristic(text.at("--mis-heuristic"));
  s.misSampling = parseMisSampling(text.at("--mis-sampling"));
  if (app.count("--mis-env-fraction") > 0)
    parseMisEnvFraction(text.at("--mis-env-fraction"), s);
  else if (s.mode == Mode::Mis)
    chooseDefaultAllocation(s);
  if (app.count("--mis-cost") > 0) s.misCost = parseMisCost(text.at("--mis-cost"));
  if (s.mode != Mode::Mis)
    refuseOptions(app, {"--mis-env-fraction", "--mis-heuristic", "--mis-sampling", "--mis-cost"}, "mis mode");
  if (s.misAllocation == MisAllocation::Fixed)
    refuseOptions(app, {"--mis-cost"}, "auto and per-pixel allocations (--mis-env-fraction auto, per-pixel)");
}

std::vector<std::string> MisMode::varianceCompanions(const RenderSettings& s) const {
  if (s.misAllocation == MisAllocation::PerPixel) return {kMisAllocationSuffix};
  return {};
}

void MisMode::validate(const RenderSettings& s) const {
  RenderMode::validate(s);
  if (s.misAllocation != MisAllocation::PerPixel) return;
  if (s.misSampling == MisSampling::OneSample)
    throw ToolError("",
                    "--mis-env-fraction per-pixel is for two-sample mis (each pixel's own n_env); give a fraction "
                    "or auto with --mis-sampling one-sample",
                    kExitUsage);
  if (s.sampler == Sampler::Sobol)
    throw ToolError("",
                    "--mis-env-fraction per-pixel needs --sampler random: sobol's environment lists follow one "
                    "n_env per pass for the whole image; give a fraction or auto with sobol",
                    kExitUsage);
}

std::string MisMode::defines(const RenderSettings& s) const {
  std::string defines;
  if (s.heuristic == MisHeuristic::Power) defines += "#define IBL_MIS_POWER 1\n";
  if (s.heuristic == MisHeuristic::Optimal) defines += "#define IBL_MIS_OPTIMAL 1\n";
  if (s.misSampling == MisSampling::OneSample) defines += "#define IBL_MIS_ONE_SAMPLE 1\n";
  if (s.misAllocation == MisAllocation::PerPixel) defines += "#define IBL_MIS_PER_PIXEL 1\n";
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
  // c_t = n_t / N from the actual counts (two-sample), or the probabilities (one-sample);
  // per-pixel: the shader's own from ibl_uMisEnvCounts.
  const double envShare = misEnvShare(s, inputs.envTableCompensated);
  if (s.misSampling == MisSampling::TwoSample)
    glUniform1i(program.uniform("ibl_uEnvSamples"), misEnvSamples(s, inputs.envTableCompensated));
  glUniform1f(program.uniform("ibl_uEnvShare"), static_cast<float>(envShare));
  glUniform1f(program.uniform("ibl_uBrdfShare"), static_cast<float>(1.0 - envShare));
}

std::unique_ptr<PassResources> MisMode::prepare(const PrepareInputs& in, RenderSettings& settings,
                                                RenderRun& run) const {
  const bool perPixel = settings.misAllocation == MisAllocation::PerPixel;
  const bool optimal = settings.heuristic == MisHeuristic::Optimal;
  if (settings.misAllocation == MisAllocation::Fixed && !optimal) {
    run.mis.envFraction = settings.misEnvFraction;
    return nullptr;
  }
  // The probes' programs are built like the render's, before its clock; their draws and the
  // allocation are inside the render seconds: part of what this render costs.
  std::optional<gl::ShaderProgram> allocationProbe, controlProbe;
  if (perPixel)
    allocationProbe.emplace(
        buildMisProbeProgram(in.brdf, in.brdfTextures, settings, in.inputs, MisProbeKind::Allocation));
  if (optimal)
    controlProbe.emplace(buildMisProbeProgram(in.brdf, in.brdfTextures, settings, in.inputs, MisProbeKind::Control));
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  HugePageArena scratch(misProbeScratchBytes(settings));
  auto resources = std::make_unique<MisPassResources>();
  // The textures the passes read, at the probes' size.
  const RenderSettings probeSize = misPixelProbeSettings(settings, 0);
  const int w = probeSize.width, h = probeSize.height;
  resources->probeScale = misProbeScale(settings);
  // The cost model weighs the auto and per-pixel allocations only: a fixed split reads no file.
  const bool weighed = settings.misAllocation != MisAllocation::Fixed;
  const MisCostModel model = !weighed ? MisCostModel{}
                             : settings.misCost
                                 ? MisCostModel{*settings.misCost, "--mis-cost"}
                                 : storedMisCost(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  if (weighed) run.mis.costModel = model.report();
  // The render's c_env per probe pixel (row 0 at the top), for the control probe and the weights.
  std::vector<double> envShares(static_cast<std::size_t>(w) * h, misEnvShare(settings, in.inputs.envTableCompensated));
  if (settings.misAllocation == MisAllocation::Image) {
    if (optimal) {
      // The image probe runs the mode's program: a_t = 0 there (balance), never a stale texture's.
      const std::vector<std::array<float, 3>> zeros(static_cast<std::size_t>(w) * h, {0, 0, 0});
      resources->alphaEnv = rgbTexture(w, h, zeros);
      resources->alphaBrdf = rgbTexture(w, h, zeros);
      in.program.use();
      resources->bind(in.program);
    }
    const MisChoice choice = chooseImageFraction(
        in, settings, model.cost, [&](const RenderSettings& p) { bindInputs(in.program, in.brdf, p, in.inputs); });
    settings.misEnvFraction = choice.fraction;
    run.mis.probe = choice.report();
    std::fill(envShares.begin(), envShares.end(), misEnvShare(settings, in.inputs.envTableCompensated));
  }
  std::optional<PerPixelChoice> pixels;
  if (perPixel) {
    pixels = allocatePerPixel(in, settings, *allocationProbe, model.cost, scratch.resource());
    for (std::size_t i = 0; i < envShares.size(); ++i)
      envShares[i] = static_cast<double>(pixels->allocation.envSamples[i]) / settings.samples;
    if (!pixels->single) {
      const std::pmr::vector<float> counts(pixels->allocation.envSamples.begin(), pixels->allocation.envSamples.end(),
                                           scratch.resource());
      resources->envCounts = gl::createFloatTexture2D(w, h, 1, counts.data());
    }
    run.mis.probe = pixels->allocation.report();
    settings.misEnvFraction = pixels->allocation.meanEnvShare;
  }
  if (optimal && pixels && pixels->single) {
    run.mis.optimalPixels = 0;  // one technique: f / p_t whatever a is
  } else if (optimal) {
    const MisControlImage probe =
        runMisControlProbe(*controlProbe, in.brdf, in.brdfTextures, settings, in.inputs, envShares, scratch.resource());
    const MisControlVariates cv = solveMisControlVariates(probe, envShares, 2, scratch.resource());
    resources->alphaEnv = rgbTexture(w, h, cv.alphaEnv);
    resources->alphaBrdf = rgbTexture(w, h, cv.alphaBrdf);
    run.mis.optimalPixels = static_cast<long long>(cv.solvedPixels);
  }
  glFinish();
  run.mis.probeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.mis.envFraction = settings.misEnvFraction;
  // Off the clock: what --variance writes, and the single program's compile (as the render's own).
  if (pixels) {
    run.companions[kMisAllocationSuffix] = allocationImage(pixels->allocation, pixels->object, settings);
    if (pixels->single) {
      prepareSingleProgram(in, settings, *pixels->single, *resources);
      run.mis.probe += std::string("; rendered by the ") + modeName(*pixels->single) + " program";
    }
  }
  return resources;
}

void MisMode::writeMetadata(Metadata& m, const RenderSettings& s, const RunFacts& f) const {
  writeEnvListMetadata(m, s);
  m["brdfibl:misHeuristic"] = heuristicName(s.heuristic);
  m["brdfibl:misSampling"] = misSamplingName(s.misSampling);
  m["brdfibl:misAllocation"] = misAllocationName(s.misAllocation);
  // Fixed: the settings say F. Auto and per-pixel: the probe's choice (per-pixel: the mean share),
  // known to the finished run only.
  const bool fractionKnown = s.misAllocation == MisAllocation::Fixed || f.misKnown;
  RenderSettings used = s;
  if (f.misKnown) used.misEnvFraction = f.mis.envFraction;
  m["brdfibl:misEnvFraction"] =
      fractionKnown ? metadataNumber(used.misEnvFraction) : misAllocationName(s.misAllocation);
  if (s.misSampling == MisSampling::TwoSample && fractionKnown && s.misAllocation != MisAllocation::PerPixel)
    m["brdfibl:misEnvSamplesPerPass"] = std::to_string(misEnvSamples(used, f.envTableCompensated));
  if (f.misKnown && !f.mis.probe.empty()) {
    m["brdfibl:misProbe"] = f.mis.probe;
    if (!f.mis.costModel.empty()) m["brdfibl:misCostModel"] = f.mis.costModel;
  }
  if (f.misKnown && f.mis.probeSeconds > 0) m["brdfibl:misProbeSeconds"] = metadataNumber(f.mis.probeSeconds);
  if (f.misKnown && f.mis.optimalPixels >= 0) m["brdfibl:misOptimalPixels"] = std::to_string(f.mis.optimalPixels);
}

RenderRun MisMode::render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                          const PassObserver& observer) const {
  checkMisAllocation(settings, inputs.envTableCompensated);
  return MonteCarloMode::render(inputs, brdf, settings, observer);
}

}  // namespace ibl::render
