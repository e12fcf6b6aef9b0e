// brdf-render: the unit sphere lit by an environment map through a BRDF,
// Monte Carlo on the GPU in passes, written as EXR and PNG (docs/brdf-render.md).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/option_use.hpp"
#include "cli/tool_main.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "core/freed_memory.hpp"
#include "core/interrupt.hpp"
#include "envmap/reconstruction.hpp"
#include "gl/context.hpp"
#include "image/pixel_check.hpp"
#include "mesh/scene_mesh.hpp"
#include "render/accumulation.hpp"
#include "render/brdf_loading.hpp"
#include "render/convergence.hpp"
#include "render/env_sample_list.hpp"
#include "render/error_log.hpp"
#include "render/legacy_arguments.hpp"
#include "render/level_check.hpp"
#include "render/preview_window.hpp"
#include "render/progress_bar.hpp"
#include "render/render_environment.hpp"
#include "render/render_limits.hpp"
#include "render/render_metadata.hpp"
#include "render/render_output.hpp"
#include "render/render_stats.hpp"
#include "render/renderer.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  namespace r = ibl::render;
  const auto start = std::chrono::steady_clock::now();
  const std::string tool = "brdf-render";
  ibl::keepFreedMemory();  // its probes and passes reuse same-sized buffers (core/freed_memory)
  CLI::App app{
      "Renders the unit sphere lit by an environment map through each BRDF (.brdf or .brdfc),\n"
      "Monte Carlo on the GPU in passes, and writes EXR (with metadata) and PNG.\n"
      "The seed's -rendering -ibl -resolution -export -samples -passes -theta -phi work too."};
  ibl::configureApp(app, tool);
  std::vector<std::string> brdfs, params;
  std::string mode = "mis", ibl, cdf, resolution = "512", exportPath, heuristic = "balance", misSampling = "two-sample",
              background = "env";
  r::RenderSettings s;
  double exposure = 0, timeBudget = 0;
  std::string reference, errorLog, statsPath;
  bool quiet = false, variance = false, sanitize = false;
  ibl::inputFile(app.add_option("brdf", brdfs,
                                "the BRDF files (.brdf, .brdfc, or measured .binary/.dat), rendered one after another")
                     ->required());
  app.add_option("--mode", mode, "uniform, env-is, brdf-is, mis, convolution or directional")->capture_default_str();
  ibl::inputFile(
      app.add_option("--ibl", ibl, "the environment: a lat-long EXR/HDR or a cube file (default envmaps/sky-sun.exr)"));
  ibl::inputFile(app.add_option("--cdf", cdf, "an envcdf distribution of that map (built in memory when absent)"));
  app.add_option("--resolution", resolution, "N or WxH")->capture_default_str();
  app.add_option("--samples", s.samples, "samples per pixel and pass")->capture_default_str();
  std::string passes, definition = "auto", order = "luminance", level = "0";
  app.add_option("--passes", passes,
                 "passes, each adding --samples samples per pixel (default 1); convolution: N or auto (the "
                 "default: one timed draw per pass)");
  app.add_option("--convolution-definition", definition, "convolution: K x K sub-cells per texel, or auto")
      ->capture_default_str();
  app.add_option("--convolution-order", order, "convolution: linear (storage) or luminance (decreasing power)")
      ->capture_default_str();
  app.add_option("--level", level, "convolution: cube level N (0 = the map's own, each next halves F) or auto")
      ->capture_default_str();
  app.add_option("--level-tolerance", s.levelTolerance, "convolution, --level auto: relMSE allowed vs level 0")
      ->capture_default_str();
  app.add_flag("--strict", s.levelStrict,
               "convolution, --level auto: fail, writing nothing, when the check of the image's cut exceeds "
               "--level-tolerance (default: a warning)");
  app.add_option("--max-draw-ms", s.maxDrawMs,
                 "convolution: target duration of one draw (default 100 on a GPU; none on llvmpipe, where the "
                 "loop limit sizes draws)");
  std::string drawPlan = "blocks";
  app.add_option("--convolution-draw-plan", drawPlan,
                 "convolution: blocks (each llvmpipe lane block's own texel range per draw, sized by its real "
                 "cost) or bound (texel ranges sized by the worst case)")
      ->check(CLI::IsMember({"blocks", "bound"}))
      ->capture_default_str();
  app.add_option("--convolution-loop-budget", s.convolutionLoopBudget,
                 "convolution, block plan: loop iterations per lane block per draw (llvmpipe stops at 65535)")
      ->capture_default_str();
  app.add_option("--theta", s.thetaDeg, "environment rotation about world +X, degrees")->capture_default_str();
  app.add_option("--phi", s.phiDeg, "environment rotation about world +Y, degrees")->capture_default_str();
  app.add_option("--export", exportPath,
                 "output path: without extension writes PATH.exr and PATH.png (default: the BRDF's name; "
                 "with several BRDFs PATH-<name>)");
  app.add_option("--param", params, "override a parameter: name=value (float, 0/1, or r,g,b)")->take_all();
  std::string camera = "ortho";
  app.add_option("--camera", camera, "ortho or persp (from +Z toward -Z)")->capture_default_str();
  app.add_option("--fov", s.fovDeg, "persp: vertical field of view in degrees")->capture_default_str();
  std::string lightDir;
  app.add_option("--light-dir", lightDir, "directional: x,y,z toward the light, world frame (default 1,1,1)");
  app.add_option("--light-irradiance", s.lightIrradiance,
                 "directional: irradiance on a surface facing the light (default pi)");
  app.add_option("--mesh", s.mesh, "sphere (analytic), plane (built in) or FILE.obj, fitted into the unit sphere")
      ->capture_default_str();
  app.add_option("--mesh-tilt", s.meshTiltDeg,
                 "rotate the mesh by DEG about world +X (the plane's normal then makes DEG with the view)");
  app.add_option("--background", background, "env, black or transparent")->capture_default_str();
  app.add_option("--exposure", exposure, "exposure of the PNG in EV (stops)")->capture_default_str();
  app.add_option("--seed", s.seed, "random seed")->capture_default_str();
  std::string sampler = "random";
  app.add_option("--sampler", sampler,
                 "Monte Carlo modes: random (independent numbers) or sobol (Owen-scrambled Sobol per pixel)")
      ->capture_default_str();
  app.add_option("--mis-heuristic", heuristic, "balance or power")->capture_default_str();
  app.add_option("--mis-sampling", misSampling, "two-sample or one-sample")->capture_default_str();
  std::string misEnvFraction = "0.5";
  app.add_option("--mis-env-fraction", misEnvFraction,
                 "mis: share of the samples drawn from the environment, F in [0, 1], or auto (a short probe "
                 "picks F per BRDF)")
      ->capture_default_str();
  std::string envListSize = std::to_string(s.envListSize);
  app.add_option("--env-list-size", envListSize,
                 "env-is, mis: environment samples drawn per draw into the list the pixels share (a power of "
                 "two in [16, 65536]; a draw takes at most this many samples per pixel)")
      ->capture_default_str();
  app.add_flag("--variance", variance, "also write the per-pixel variance of the mean as PATH.variance.exr");
  app.add_flag("--sanitize", sanitize, "zero NaN, Inf and negative texels of the map instead of refusing it");
  app.add_option("--time-budget", timeBudget, "stop after the pass that crosses this many render seconds");
  ibl::inputFile(app.add_option("--reference", reference, "a reference EXR for --error-log"));
  ibl::outputFile(
      app.add_option("--error-log", errorLog, "CSV after each pass: pass,spp,seconds,mse,relmse,nan_count,sampler")
          ->needs(app.get_option("--reference")));
  std::string schedule = "every";
  app.add_option("--error-log-schedule", schedule, "every pass, or geometric: passes 1, 2, 4, 8... and the last")
      ->check(CLI::IsMember({"every", "geometric"}))
      ->capture_default_str();
  ibl::outputFile(app.add_option("--stats", statsPath, "write a JSON summary of each render"));
  app.add_flag("--quiet", quiet, "print nothing but errors (no progress bar either)");
  app.add_flag("--verbose", s.verbose, "convolution: print each planning step's wall and CPU seconds to stderr");
  std::string measuredSampling = "cosine", measuredCache;
  app.add_option("--measured-sampling", measuredSampling,
                 "measured data (.binary): cosine, or tabulated (built from the data once, cached)")
      ->capture_default_str();
  app.add_option("--measured-sampling-cache", measuredCache,
                 "tabulated: the cache file (default FILE.binary.sampling)");
  r::ConvergenceOptions converge;
  app.add_option("--checkpoint-every", converge.checkpointEvery,
                 "write the image so far to PATH.checkpoint.exr every N passes (marked incomplete)")
      ->check(ibl::atLeast(1));
  app.add_flag("--preview", converge.preview, "show the image after each pass in a window (needs a display)");
  app.add_flag("--preview-hold", converge.previewHold, "keep the preview window open until it is closed")
      ->needs(app.get_option("--preview"));

  ibl::addAllowHugeFlag(app);

  std::vector<std::string> rewritten = r::rewriteLegacyArguments(argc, argv);
  std::vector<char*> args;
  for (auto& a : rewritten) args.push_back(a.data());
  if (auto code = ibl::parseCommandLine(app, static_cast<int>(args.size()), args.data())) return *code;

  return ibl::runGuarded(tool, [&] {
    s.mode = r::parseMode(mode);
    r::parsePasses(passes.empty() ? (s.mode == r::Mode::Convolution ? "auto" : "1") : passes, s);
    if (s.mode != r::Mode::Convolution) {
      for (const char* option : {"--convolution-definition", "--convolution-order", "--level", "--level-tolerance",
                                 "--strict", "--max-draw-ms", "--convolution-draw-plan", "--convolution-loop-budget"})
        if (app.count(option) > 0)
          throw ibl::ToolError("", std::string(option) + " is for the convolution mode", ibl::kExitUsage);
    }
    s.convolutionDefinition = r::parseConvolutionDefinition(definition);
    s.convolutionOrder = r::parseConvolutionOrder(order);
    s.level = r::parseLevel(level);
    s.convolutionBlockPlan = drawPlan == "blocks";
    s.heuristic = r::parseHeuristic(heuristic);
    s.misSampling = r::parseMisSampling(misSampling);
    r::parseMisEnvFraction(misEnvFraction, s);
    if (s.mode != r::Mode::Mis && app.count("--mis-env-fraction") > 0)
      throw ibl::ToolError("", "--mis-env-fraction is for the mis mode", ibl::kExitUsage);
    s.sampler = r::parseSampler(sampler);
    if ((s.mode == r::Mode::Convolution || s.mode == r::Mode::Directional) && app.count("--sampler") > 0)
      throw ibl::ToolError("", "--sampler is for the Monte Carlo modes", ibl::kExitUsage);
    if (s.sampler == r::Sampler::Sobol && variance)
      throw ibl::ToolError("",
                           "--variance under --sampler sobol: a scrambled Sobol render's sample spread is not its "
                           "error; estimate it across seeds",
                           ibl::kExitUsage);
    s.envListSize = r::parseEnvListSize(envListSize);
    if (!r::usesEnvDistribution(s.mode) && app.count("--env-list-size") > 0)
      throw ibl::ToolError("", "--env-list-size is for the env-is and mis modes", ibl::kExitUsage);
    s.background = r::parseBackground(background);
    s.camera = r::parseCamera(camera);
    ibl::refuseUnlessUsed(app, s.mode == r::Mode::Mis, {"--mis-heuristic", "--mis-sampling"}, "is for the mis mode");
    ibl::refuseUnlessUsed(app, s.mode == r::Mode::Directional, {"--light-dir", "--light-irradiance"},
                          "is for the directional mode");
    ibl::refuseUnlessUsed(app, s.camera == r::Camera::Persp, {"--fov"}, "is for --camera persp");
    ibl::refuseUnlessUsed(app, !errorLog.empty(), {"--error-log-schedule"}, "is for --error-log");
    ibl::refuseUnlessUsed(app, measuredSampling == "tabulated", {"--measured-sampling-cache"},
                          "is for --measured-sampling tabulated");
    r::parseResolution(resolution, s.width, s.height);
    if (!lightDir.empty()) s.lightDirection = r::parseDirection("--light-dir", lightDir);
    r::validate(s);
    r::checkRenderLimits(s);
    if (!cdf.empty() && !r::usesEnvDistribution(s.mode))
      throw ibl::ToolError(cdf, "the " + mode + " mode does not use an environment distribution", ibl::kExitUsage);
    if (app.count("--time-budget") > 0 && !(timeBudget > 0))
      throw ibl::ToolError("", "--time-budget must be a positive number of seconds (leave it out for none)",
                           ibl::kExitUsage);
    if (!reference.empty() && errorLog.empty())
      throw ibl::ToolError(reference, "--reference is for --error-log: give both", ibl::kExitUsage);
    std::optional<r::ErrorLog> log;
    if (!errorLog.empty()) {
      if (brdfs.size() > 1) throw ibl::ToolError(errorLog, "--error-log takes one BRDF", ibl::kExitUsage);
      const bool sampled = s.mode != r::Mode::Convolution && s.mode != r::Mode::Directional;
      log.emplace(reference, sampled ? r::samplerName(s.sampler) : "none");
    }
    if (converge.preview) r::requirePreviewDisplay();
    const ibl::InterruptGuard interrupts;  // Ctrl-C and SIGTERM stop after the pass in flight
    std::vector<r::RenderStats> stats;
    std::vector<ibl::brdf::CompiledBrdf> loaded;
    const ibl::measured::MeasuredOptions measured{ibl::measured::parseMeasuredSampling(measuredSampling),
                                                  measuredCache};
    for (const auto& b : brdfs) loaded.push_back(r::loadRenderBrdf(b, params, measured, quiet));
    const bool anyMeasured = std::any_of(loaded.begin(), loaded.end(), [](const auto& b) { return b.measured; });
    ibl::refuseUnlessUsed(app, anyMeasured, {"--measured-sampling"}, "is for measured BRDFs (.binary, .dat)");
    std::vector<fs::path> exports;
    for (const auto& b : loaded) {
      const std::string stem = fs::path(b.displayName).stem().string();
      fs::path e = exportPath.empty()   ? fs::path(stem)
                   : loaded.size() == 1 ? fs::path(exportPath)
                                        : fs::path(exportPath + "-" + stem);
      r::declareExportFiles(e, variance, b.displayName);  // a bad extension, an input, a file twice: before any work
      exports.push_back(e);
    }
    // The mesh before the environment: a malformed OBJ fails fast.
    std::optional<ibl::mesh::TriangleMesh> sceneMesh;
    r::RunFacts meshFacts;
    if (r::usesMesh(s)) {
      sceneMesh = ibl::mesh::loadSceneMesh(s.mesh, s.meshTiltDeg);
      meshFacts.meshTriangles = sceneMesh->triangles();
      meshFacts.meshNormalsComputed = sceneMesh->normalsComputed;
      meshFacts.meshTangentsFromUvs = sceneMesh->tangentsFromUvs;
    }
    const fs::path iblPath = ibl.empty() ? ibl::dataPath("envmaps/sky-sun.exr") : fs::path(ibl);
    const r::RenderEnvironment env = r::loadRenderEnvironment(iblPath, cdf, mode, sanitize);
    if (env.input.sanitizedValues > 0 && !quiet)
      ibl::reportNote(tool, iblPath.string() + ": " + std::to_string(env.input.sanitizedValues) +
                                " NaN, Inf or negative values set to 0 (--sanitize)");
    ibl::gl::Context context = converge.preview ? r::openPreviewContext(s.width, s.height, tool) : ibl::gl::Context();
    std::optional<r::PreviewWindow> preview;
    if (converge.preview) preview.emplace(*context.window());
    r::Renderer renderer(env.input.cube, env.distribution ? &*env.distribution : nullptr);
    renderer.setGlRenderer(context.info().renderer);
    if (sceneMesh) renderer.setMesh(*sceneMesh, s);
    for (std::size_t k = 0; k < loaded.size(); ++k) {
      const bool convolution = s.mode == r::Mode::Convolution;
      const long long sppPerPass = s.mode == r::Mode::Directional || convolution ? 1 : s.samples;
      // The convolution's pass count is known only once planned (auto): 0, the bar shows passes done.
      const int passesPlanned = s.passesAuto ? 0 : s.passes;
      r::ProgressBar bar(!quiet, exports[k].filename().string(), passesPlanned, static_cast<int>(sppPerPass));
      // The output image of the accumulation after some passes: the final one, a checkpoint's, an interrupted one's.
      double totalSeconds = 0;
      const auto resolveRun = [&](const r::Accumulation& a, int passesDone, double renderSeconds,
                                  const r::RenderRun* finished) {
        r::RenderSettings done = s;
        done.passes = passesDone;
        r::Resolved out = r::resolve(a, s.background);
        r::RunFacts facts = meshFacts;
        facts.environment = iblPath.string();
        facts.environmentHash = env.hash;
        facts.reconstruction = ibl::reconstructionName(env.input.cube.reconstruction);
        facts.cdf = cdf;
        facts.envTableCompensated = env.distribution && env.distribution->info.misCompensated;
        facts.renderSeconds = renderSeconds;
        facts.nanCount = out.nanCount;
        facts.overflowPixels = out.overflowPixels;
        facts.sanitizedTexels = env.input.sanitizedValues;
        facts.glRenderer = context.info().renderer;
        if (finished) {
          facts.convolution = finished->convolution;
          facts.mis = finished->mis;
          facts.misKnown = true;
        }
        facts.totalSeconds = totalSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        out.colour.metadata = r::renderMetadata(loaded[k], done, facts);
        if (loaded[k].measured) out.colour.metadata["brdfibl:measuredSampling"] = measuredSampling;
        if (timeBudget > 0) out.colour.metadata["brdfibl:timeBudget"] = std::to_string(timeBudget);
        return out;
      };
      r::ConvergenceWatch watch(
          converge, exports[k], passesPlanned, s.background, exposure,
          [&](const r::Accumulation& a, int passesDone, double seconds) {
            return resolveRun(a, passesDone, seconds, nullptr).colour;
          },
          preview ? &*preview : nullptr);
      // Always observed: SIGINT/SIGTERM are polled after each pass.
      const r::PassObserver observer = [&](const r::PassProgress& p) {
        bar.update(p.passesDone, p.seconds);
        const bool last = (!s.passesAuto && p.passesDone == s.passes) || (timeBudget > 0 && p.seconds >= timeBudget);
        const bool due = schedule == "every" || last || (p.passesDone & (p.passesDone - 1)) == 0;
        if (log && due) {
          const r::Resolved now = r::resolve(p.read(), s.background);
          log->record(p.passesDone, p.spp, p.seconds, now.colour, now.nanCount);
        }
        const bool go = watch.afterPass(p);
        return go && !(timeBudget > 0 && p.seconds >= timeBudget);
      };
      const r::RenderRun run = renderer.render(loaded[k], s, observer);
      r::enforceLevelCheck(run.convolution, s, tool, exports[k].string());
      r::Resolved out = resolveRun(run.accumulation, run.passesDone, run.renderSeconds, &run);
      if (const int signal = ibl::pendingInterrupt()) {
        watch.writeInterrupted(out.colour, signal);
        ibl::reportError(tool, watch.checkpoint().string(),
                         std::string("interrupted by ") + ibl::interruptName(signal) + " after pass " +
                             std::to_string(run.passesDone) + " of " +
                             (passesPlanned > 0 ? std::to_string(passesPlanned) : std::string("auto")) +
                             ": the image so far is written here, marked incomplete; no final output");
        return ibl::interruptExitCode(signal);
      }
      r::markComplete(out.colour.metadata, passesPlanned > 0 ? passesPlanned : run.passesDone);
      if (const std::size_t negative = ibl::countNegativeValues(out.colour); negative > 0)
        ibl::reportNote(tool, loaded[k].displayName + ": warning: " + std::to_string(negative) +
                                  " negative pixel values: the BRDF returns negative values (f_r must be >= 0)");
      if (out.overflowPixels > 0)
        ibl::reportNote(tool, exports[k].string() + ": " + std::to_string(out.overflowPixels) +
                                  " pixels overflowed float accumulation (sample values above ~1.8e19): their "
                                  "variance is Inf (brdfibl:overflowPixels)");
      r::writeRenderOutputs(exports[k], out.colour, variance ? &out.variance : nullptr, exposure);
      watch.finished();
      if (log) log->write(errorLog);
      r::RenderStats stat{loaded[k].sourcePath, exports[k].string(), r::modeName(s.mode), sppPerPass * run.passesDone,
                          run.passesDone,       run.draws,           run.renderSeconds,   totalSeconds,
                          out.objectPixels,     out.samples,         out.nanCount};
      if (convolution) {
        const auto& c = run.convolution;
        const long long k2 = static_cast<long long>(c.definition) * c.definition;
        stat.spp = static_cast<long long>(c.texelsVisited) * k2;
        stat.objectSamples = static_cast<double>(out.objectPixels) * static_cast<double>(stat.spp);
        stat.texels = static_cast<long long>(c.texels);
        stat.texelsVisited = static_cast<long long>(c.texelsVisited);
        stat.definition = c.definition;
        stat.level = c.level;
      }
      stats.push_back(stat);
      if (!quiet) {
        const double sps = run.renderSeconds > 0 ? stat.objectSamples / run.renderSeconds : 0;
        std::cerr << tool << ": " << exports[k].string() << ": " << r::modeName(s.mode) << ", "
                  << out.colour.metadata["brdfibl:spp"] << " spp, " << run.renderSeconds << " s render, " << sps / 1e6
                  << " M object samples/s, " << out.nanCount << " NaN\n";
      }
    }
    if (!statsPath.empty()) r::writeStats(statsPath, stats);
    if (preview && converge.previewHold) {
      ibl::reportNote(tool, "preview: close the window (or press Ctrl-C) to exit");
      preview->hold();
    }
    return 0;
  });
}
