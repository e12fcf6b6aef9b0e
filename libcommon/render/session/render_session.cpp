#include "render/session/render_session.hpp"

#include <algorithm>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/file_options.hpp"
#include "cli/number_checks.hpp"
#include "cli/option_use.hpp"
#include "cli/tool_main.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "envmap/reconstruction.hpp"
#include "gl/gl.hpp"
#include "image/pixel_check.hpp"
#include "mesh/scene_mesh.hpp"
#include "render/brdf_loading.hpp"
#include "render/convolution/level_check.hpp"
#include "render/session/progress_bar.hpp"
#include "render/session/render_limits.hpp"
#include "render/session/render_metadata.hpp"
#include "render/session/render_output.hpp"

namespace ibl::render {

namespace {

std::vector<std::filesystem::path> exportPaths(const SessionOptions& o, const std::vector<brdf::CompiledBrdf>& brdfs) {
  namespace fs = std::filesystem;
  std::vector<fs::path> exports;
  for (const auto& b : brdfs) {
    const std::string stem = fs::path(b.displayName).stem().string();
    // Several BRDFs: PATH-<name>, the name before an .exr or .png extension (x.exr: x-<name>.exr).
    const fs::path path(o.exportPath);
    const std::string ext = path.extension().string();
    const bool typed = ext == ".exr" || ext == ".png";
    fs::path e = o.exportPath.empty() ? fs::path(stem)
                 : brdfs.size() == 1  ? path
                 : typed              ? fs::path(path).replace_extension().concat("-" + stem + ext)
                                      : fs::path(o.exportPath + "-" + stem);
    // A bad extension, an input, a file twice: before any work.
    declareExportFiles(e, o.variance, b.displayName, renderMode(o.settings.mode).varianceCompanions(o.settings));
    exports.push_back(e);
  }
  return exports;
}

std::vector<brdf::CompiledBrdf> loadBrdfs(const CLI::App& app, const std::vector<std::string>& paths,
                                          const SessionOptions& o) {
  const measured::MeasuredOptions measured{measured::parseMeasuredSampling(o.measuredSampling), o.measuredCache};
  std::vector<brdf::CompiledBrdf> loaded;
  for (const auto& b : paths) loaded.push_back(loadRenderBrdf(b, o.params, measured, o.quiet));
  const bool anyMeasured = std::any_of(loaded.begin(), loaded.end(), [](const auto& b) { return b.measured; });
  refuseUnlessUsed(app, anyMeasured, {"--measured-sampling"}, "is for measured BRDFs (.binary, .dat)");
  return loaded;
}

// The mesh before the environment: a malformed OBJ fails fast.
std::optional<mesh::TriangleMesh> loadMesh(const RenderSettings& s) {
  if (!usesMesh(s)) return std::nullopt;
  return mesh::loadSceneMesh(s.mesh, s.meshTiltDeg);
}

}  // namespace

void addSessionOptions(CLI::App& app, SessionOptions& o) {
  RenderSettings& s = o.settings;
  app.add_option("--mode", o.mode, "uniform, env-is, brdf-is, mis, convolution or directional")->capture_default_str();
  inputFile(app.add_option("--ibl", o.ibl,
                           "the environment: a lat-long EXR/HDR or a cube file (default envmaps/sky-sun.exr)"));
  inputFile(app.add_option("--cdf", o.cdf, "an envcdf distribution of that map (built in memory when absent)"));
  app.add_option("--resolution", o.resolution, "N or WxH")->capture_default_str();
  app.add_option("--samples", s.samples, "samples per pixel and pass")->capture_default_str();
  app.add_option("--passes", o.passes,
                 "passes, each adding --samples samples per pixel (default 1); convolution: N or auto (the "
                 "default: one timed draw per pass)");
  app.add_option("--theta", s.thetaDeg, "environment rotation about world +X, degrees")->capture_default_str();
  app.add_option("--phi", s.phiDeg, "environment rotation about world +Y, degrees")->capture_default_str();
  app.add_option("--export", o.exportPath,
                 "output path: without extension writes PATH.exr and PATH.png (default: the BRDF's name; "
                 "with several BRDFs PATH-<name>)");
  app.add_option("--param", o.params, "override a parameter: name=value (float, 0/1, or r,g,b)")->take_all();
  app.add_option("--camera", o.camera, "ortho or persp (from +Z toward -Z)")->capture_default_str();
  app.add_option("--fov", s.fovDeg, "persp: vertical field of view in degrees")->capture_default_str();
  app.add_option("--mesh", s.mesh, "sphere (analytic), plane (built in) or FILE.obj, fitted into the unit sphere")
      ->capture_default_str();
  app.add_option("--mesh-tilt", s.meshTiltDeg,
                 "rotate the mesh by DEG about world +X (the plane's normal then makes DEG with the view)");
  app.add_option("--background", o.background, "env, black or transparent")->capture_default_str();
  app.add_option("--exposure", o.exposure, "exposure of the PNG in EV (stops)")->capture_default_str();
  app.add_option("--seed", s.seed, "random seed")->capture_default_str();
  app.add_option("--sampler", o.sampler,
                 "Monte Carlo modes: random (independent numbers) or sobol (Owen-scrambled Sobol per pixel)")
      ->capture_default_str();
  addModeOptions(app, s, o.modeText);
  app.add_flag("--variance", o.variance, "also write the per-pixel variance of the mean as PATH.variance.exr");
  app.add_flag("--sanitize", o.sanitize, "zero NaN, Inf and negative texels of the map instead of refusing it");
  app.add_option("--time-budget", o.timeBudget, "stop after the pass that crosses this many render seconds");
  inputFile(app.add_option("--reference", o.reference, "a reference EXR for --error-log"));
  outputFile(
      app.add_option("--error-log", o.errorLog, "CSV after each pass: pass,spp,seconds,mse,relmse,nan_count,sampler")
          ->needs(app.get_option("--reference")));
  app.add_option("--error-log-schedule", o.errorLogSchedule,
                 "every pass, or geometric: passes 1, 2, 4, 8... and the last")
      ->check(CLI::IsMember({"every", "geometric"}))
      ->capture_default_str();
  outputFile(app.add_option("--stats", o.statsPath, "write a JSON summary of each render"));
  app.add_flag("--quiet", o.quiet, "print nothing but errors (no progress bar either)");
  app.add_flag("--verbose", s.verbose,
               "print the load steps' wall and CPU seconds to stderr, and the convolution's planning steps'");
  app.add_option("--measured-sampling", o.measuredSampling,
                 "measured data (.binary): cosine, or tabulated (built from the data once, cached)")
      ->capture_default_str();
  app.add_option("--measured-sampling-cache", o.measuredCache,
                 "tabulated: the cache file (default FILE.binary.sampling)");
  app.add_option("--checkpoint-every", o.converge.checkpointEvery,
                 "write the image so far to PATH.checkpoint.exr every N passes (marked incomplete)")
      ->check(atLeast(1));
  app.add_flag("--preview", o.converge.preview, "show the image after each pass in a window (needs a display)");
  app.add_flag("--preview-hold", o.converge.previewHold, "keep the preview window open until it is closed")
      ->needs(app.get_option("--preview"));
}

void readSessionOptions(const CLI::App& app, SessionOptions& o, std::size_t brdfCount) {
  RenderSettings& s = o.settings;
  s.mode = parseMode(o.mode);
  const RenderMode& mode = renderMode(s.mode);
  parsePasses(o.passes.empty() ? mode.defaultPasses() : o.passes, s);
  // Before the modes' options: mis's default allocation reads the sampler and the size.
  s.sampler = parseSampler(o.sampler);
  parseResolution(o.resolution, s.width, s.height);
  readModeOptions(app, o.modeText, s);
  if (!mode.takesSampler()) refuseOptions(app, {"--sampler"}, "Monte Carlo modes");
  if (s.sampler == Sampler::Sobol && o.variance)
    throw ToolError("",
                    "--variance under --sampler sobol: a scrambled Sobol render's sample spread is not its error; "
                    "estimate it across seeds",
                    kExitUsage);
  s.background = parseBackground(o.background);
  s.camera = parseCamera(o.camera);
  refuseUnlessUsed(app, s.camera == Camera::Persp, {"--fov"}, "is for --camera persp");
  refuseUnlessUsed(app, !o.errorLog.empty(), {"--error-log-schedule"}, "is for --error-log");
  const bool exrOnly = brdfCount == 1 && lowerExtension(o.exportPath) == ".exr";  // several: PATH-<name>, both
  refuseUnlessUsed(app, !exrOnly || o.converge.preview, {"--exposure"},
                   "sets the brightness of the PNG (and of --preview), and this export is EXR only");
  refuseUnlessUsed(app, o.measuredSampling == "tabulated", {"--measured-sampling-cache"},
                   "is for --measured-sampling tabulated");
  validate(s);
  mode.validate(s);
  checkRenderLimits(s);
  if (!o.cdf.empty() && !mode.usesEnvDistribution())
    throw ToolError(o.cdf, "the " + o.mode + " mode does not use an environment distribution", kExitUsage);
  if (app.count("--time-budget") > 0 && !(o.timeBudget > 0))
    throw ToolError("", "--time-budget must be a positive number of seconds (leave it out for none)", kExitUsage);
  if (!o.reference.empty() && o.errorLog.empty())
    throw ToolError(o.reference, "--reference is for --error-log: give both", kExitUsage);
  if (!o.errorLog.empty() && brdfCount > 1) throw ToolError(o.errorLog, "--error-log takes one BRDF", kExitUsage);
  if (o.converge.preview) requirePreviewDisplay();
}

RenderSession::RenderSession(std::string tool, const CLI::App& app, const SessionOptions& o,
                             const std::vector<std::string>& brdfPaths, std::chrono::steady_clock::time_point start)
    : tool_(std::move(tool)),
      options_(o),
      settings_(o.settings),
      mode_(renderMode(o.settings.mode)),
      start_(start),
      steps_(tool_, o.settings.verbose),
      log_(o.errorLog.empty()
               ? std::nullopt
               : std::optional<ErrorLog>(std::in_place, o.reference,
                                         mode_.takesSampler() ? samplerName(o.settings.sampler) : std::string("none"))),
      brdfs_(loadBrdfs(app, brdfPaths, o)),
      exports_(exportPaths(o, brdfs_)),
      mesh_(loadMesh(o.settings)),
      iblPath_(o.ibl.empty() ? dataPath("envmaps/sky-sun.exr") : std::filesystem::path(o.ibl)),
      env_(loadEnvironment()),
      context_(o.converge.preview ? openPreviewContext(o.settings.width, o.settings.height, tool_) : gl::Context()) {
  steps_.step("opened the GL context");
  if (env_.input.sanitizedValues > 0 && !o.quiet)
    reportNote(tool_, iblPath_.string() + ": " + std::to_string(env_.input.sanitizedValues) +
                          " NaN, Inf or negative values set to 0 (--sanitize)");
  if (o.converge.preview) preview_.emplace(*context_.window());
  renderer_.emplace(env_.input.cube, env_.distribution ? &*env_.distribution : nullptr);
  if (settings_.verbose) glFinish();  // so the step holds the driver's copy, as the convolution's steps do
  steps_.step("uploaded the environment (cube and table) to GL textures");
  renderer_->setGlRenderer(context_.info().renderer);
  if (mesh_) renderer_->setMesh(*mesh_, settings_);
}

RenderEnvironment RenderSession::loadEnvironment() {
  steps_.step("read the BRDFs, the mesh and any reference");
  return loadRenderEnvironment(iblPath_, options_.cdf, options_.mode, options_.sanitize, steps_);
}

RunFacts RenderSession::factsOf(const Resolved& out, double renderSeconds, const RenderRun* finished) const {
  RunFacts facts;
  if (mesh_) {
    facts.meshTriangles = mesh_->triangles();
    facts.meshNormalsComputed = mesh_->normalsComputed;
    facts.meshTangentsFromUvs = mesh_->tangentsFromUvs;
  }
  facts.environment = iblPath_.string();
  facts.environmentHash = env_.hash;
  facts.reconstruction = reconstructionName(env_.input.cube.reconstruction);
  facts.cdf = options_.cdf;
  facts.envTableCompensated = env_.distribution && env_.distribution->info.misCompensated;
  facts.renderSeconds = renderSeconds;
  facts.nanCount = out.nanCount;
  facts.overflowPixels = out.overflowPixels;
  facts.sanitizedTexels = env_.input.sanitizedValues;
  facts.glRenderer = context_.info().renderer;
  if (finished) {
    facts.convolution = finished->convolution;
    facts.mis = finished->mis;
    facts.misKnown = true;
  }
  facts.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return facts;
}

int RenderSession::render(std::size_t k) {
  const SessionOptions& o = options_;
  const RenderSettings& s = settings_;
  const brdf::CompiledBrdf& brdf = brdfs_[k];
  const std::filesystem::path& exportPath = exports_[k];
  // The convolution's pass count is known only once planned (auto): 0, the bar shows passes done.
  const int passesPlanned = s.passesAuto ? 0 : s.passes;
  ProgressBar bar(!o.quiet, exportPath.filename().string(), passesPlanned,
                  mode_.takesSamples() ? mode_.samplesPerPass(s) : 1);
  // The output image of the accumulation after some passes: the final one, a checkpoint's, an interrupted one's.
  double totalSeconds = 0;
  const auto resolveRun = [&](const Accumulation& a, int passesDone, double renderSeconds, const RenderRun* finished) {
    RenderSettings done = s;
    done.passes = passesDone;
    Resolved out = resolve(a, s.background);
    const RunFacts facts = factsOf(out, renderSeconds, finished);
    totalSeconds = facts.totalSeconds;
    out.colour.metadata = renderMetadata(brdf, done, facts);
    if (brdf.measured) out.colour.metadata["brdfibl:measuredSampling"] = o.measuredSampling;
    if (o.timeBudget > 0) out.colour.metadata["brdfibl:timeBudget"] = std::to_string(o.timeBudget);
    return out;
  };
  ConvergenceWatch watch(
      o.converge, exportPath, passesPlanned, s.background, o.exposure,
      [&](const Accumulation& a, int passesDone, double seconds) {
        return resolveRun(a, passesDone, seconds, nullptr).colour;
      },
      preview_ ? &*preview_ : nullptr);
  // Always observed: SIGINT/SIGTERM are polled after each pass.
  const PassObserver observer = [&](const PassProgress& p) {
    bar.update(p.passesDone, p.seconds);
    const bool overBudget = o.timeBudget > 0 && p.seconds >= o.timeBudget;
    const bool last = (!s.passesAuto && p.passesDone == s.passes) || overBudget;
    const bool due = o.errorLogSchedule == "every" || last || (p.passesDone & (p.passesDone - 1)) == 0;
    if (log_ && due) {
      const Resolved now = resolve(p.read(), s.background);
      log_->record(p.passesDone, p.spp, p.seconds, now.colour, now.nanCount);
    }
    return watch.afterPass(p) && !overBudget;
  };
  const RenderRun run = renderer_->render(brdf, s, observer);
  enforceLevelCheck(run.convolution, s, tool_, exportPath.string());
  Resolved out = resolveRun(run.accumulation, run.passesDone, run.renderSeconds, &run);
  if (const int signal = pendingInterrupt()) {
    watch.writeInterrupted(out.colour, signal);
    reportError(tool_, watch.checkpoint().string(),
                std::string("interrupted by ") + interruptName(signal) + " after pass " +
                    std::to_string(run.passesDone) + " of " +
                    (passesPlanned > 0 ? std::to_string(passesPlanned) : std::string("auto")) +
                    ": the image so far is written here, marked incomplete; no final output");
    return interruptExitCode(signal);
  }
  markComplete(out.colour.metadata, passesPlanned > 0 ? passesPlanned : run.passesDone);
  if (const std::size_t negative = countNegativeValues(out.colour); negative > 0 && !mode_.mayGoNegative(s))
    reportNote(tool_, brdf.displayName + ": warning: " + std::to_string(negative) +
                          " negative pixel values: the BRDF returns negative values (f_r must be >= 0)");
  if (out.overflowPixels > 0)
    reportNote(tool_, exportPath.string() + ": " + std::to_string(out.overflowPixels) +
                          " pixels overflowed float accumulation (sample values above ~1.8e19): their variance is "
                          "Inf (brdfibl:overflowPixels)");
  writeRenderOutputs(exportPath, out.colour, o.variance ? &out.variance : nullptr, o.exposure, run.companions);
  watch.finished();
  if (log_) log_->write(o.errorLog);
  RenderSettings done = s;
  done.passes = run.passesDone;
  const RenderStats stat = renderStats(mode_, done, factsOf(out, run.renderSeconds, &run), run.draws, out,
                                       brdf.sourcePath, exportPath.string(), totalSeconds);
  stats_.push_back(stat);
  if (!o.quiet) {
    const double sps = run.renderSeconds > 0 ? stat.objectSamples / run.renderSeconds : 0;
    std::cerr << tool_ << ": " << exportPath.string() << ": " << mode_.name() << ", " << stat.spp << " spp, "
              << run.renderSeconds << " s render, " << sps / 1e6 << " M object samples/s, " << out.nanCount << " NaN\n";
  }
  return 0;
}

void RenderSession::finish() {
  if (!options_.statsPath.empty()) writeStats(options_.statsPath, stats_);
  if (preview_ && options_.converge.previewHold) {
    reportNote(tool_, "preview: close the window (or press Ctrl-C) to exit");
    preview_->hold();
  }
}

}  // namespace ibl::render
