// brdf-render: the unit sphere lit by an environment map through a BRDF,
// Monte Carlo on the GPU in passes, written as EXR and PNG (docs/brdf-render.md).
#include <chrono>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/tool_main.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "gl/context.hpp"
#include "render/accumulation.hpp"
#include "render/brdf_loading.hpp"
#include "render/legacy_arguments.hpp"
#include "render/render_environment.hpp"
#include "render/render_metadata.hpp"
#include "render/render_output.hpp"
#include "render/renderer.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  namespace r = ibl::render;
  const auto start = std::chrono::steady_clock::now();
  const std::string tool = "brdf-render";
  CLI::App app{
      "Renders the unit sphere lit by an environment map through each BRDF (.brdf or .brdfc),\n"
      "Monte Carlo on the GPU in passes, and writes EXR (with metadata) and PNG.\n"
      "The seed's -rendering -ibl -resolution -export -samples -passes -theta -phi work too."};
  ibl::configureApp(app, tool);
  std::vector<std::string> brdfs, params;
  std::string mode = "mis", ibl, cdf, resolution = "512", exportPath, heuristic = "balance", misSampling = "two-sample",
              background = "env";
  r::RenderSettings s;
  double exposure = 0;
  bool quiet = false, variance = false, sanitize = false;
  app.add_option("brdf", brdfs, "the BRDF files (.brdf or .brdfc), rendered one after another")->required();
  app.add_option("--mode", mode, "uniform, env-is, brdf-is, mis or directional")->capture_default_str();
  app.add_option("--ibl", ibl, "the environment: a lat-long EXR/HDR or a cube file (default envmaps/sky-sun.exr)");
  app.add_option("--cdf", cdf, "an envcdf distribution of that map (built in memory when absent)");
  app.add_option("--resolution", resolution, "N or WxH")->capture_default_str();
  app.add_option("--samples", s.samples, "samples per pixel and pass")->capture_default_str();
  app.add_option("--passes", s.passes, "passes, each adding --samples samples per pixel")->capture_default_str();
  app.add_option("--theta", s.thetaDeg, "environment rotation about world +X, degrees")->capture_default_str();
  app.add_option("--phi", s.phiDeg, "environment rotation about world +Y, degrees")->capture_default_str();
  app.add_option("--export", exportPath,
                 "output path: without extension writes PATH.exr and PATH.png (default: the BRDF's name; "
                 "with several BRDFs PATH-<name>)");
  app.add_option("--param", params, "override a parameter: name=value (float, 0/1, or r,g,b)")->take_all();
  app.add_option("--background", background, "env, black or transparent")->capture_default_str();
  app.add_option("--exposure", exposure, "exposure of the PNG in EV (stops)")->capture_default_str();
  app.add_option("--seed", s.seed, "random seed")->capture_default_str();
  app.add_option("--mis-heuristic", heuristic, "balance or power")->capture_default_str();
  app.add_option("--mis-sampling", misSampling, "two-sample or one-sample")->capture_default_str();
  app.add_flag("--variance", variance, "also write the per-pixel variance of the mean as PATH.variance.exr");
  app.add_flag("--sanitize", sanitize, "zero NaN, Inf and negative texels of the map instead of refusing it");
  app.add_flag("--quiet", quiet, "print nothing but errors");

  std::vector<std::string> rewritten = r::rewriteLegacyArguments(argc, argv);
  std::vector<char*> args;
  for (auto& a : rewritten) args.push_back(a.data());
  if (auto code = ibl::parseCommandLine(app, static_cast<int>(args.size()), args.data())) return *code;

  return ibl::runGuarded(tool, [&] {
    s.mode = r::parseMode(mode);
    s.heuristic = r::parseHeuristic(heuristic);
    s.misSampling = r::parseMisSampling(misSampling);
    s.background = r::parseBackground(background);
    r::parseResolution(resolution, s.width, s.height);
    r::validate(s);
    if (!cdf.empty() && !r::usesEnvDistribution(s.mode))
      throw ibl::ToolError(cdf, "the " + mode + " mode does not use an environment distribution", ibl::kExitUsage);
    std::vector<ibl::brdf::CompiledBrdf> loaded;
    for (const auto& b : brdfs) loaded.push_back(r::loadRenderBrdf(b, params));
    std::vector<fs::path> exports;
    for (const auto& b : loaded) {
      const std::string stem = fs::path(b.displayName).stem().string();
      fs::path e = exportPath.empty()   ? fs::path(stem)
                   : loaded.size() == 1 ? fs::path(exportPath)
                                        : fs::path(exportPath + "-" + stem);
      r::exportFiles(e);  // refuses a bad extension before any work
      exports.push_back(e);
    }
    const fs::path iblPath = ibl.empty() ? ibl::dataPath("envmaps/sky-sun.exr") : fs::path(ibl);
    const r::RenderEnvironment env = r::loadRenderEnvironment(iblPath, cdf, mode, sanitize);
    if (env.input.sanitizedValues > 0 && !quiet)
      ibl::reportNote(tool, iblPath.string() + ": " + std::to_string(env.input.sanitizedValues) +
                                " NaN, Inf or negative values set to 0 (--sanitize)");
    ibl::gl::Context context;
    const r::Renderer renderer(env.input.cube, env.distribution ? &*env.distribution : nullptr);
    for (std::size_t k = 0; k < loaded.size(); ++k) {
      const r::RenderRun run = renderer.render(loaded[k], s);
      r::Resolved out = r::resolve(run.accumulation, s.background);
      r::RunFacts facts;
      facts.environment = iblPath.string();
      facts.environmentHash = env.hash;
      facts.cdf = cdf;
      facts.renderSeconds = run.renderSeconds;
      facts.nanCount = out.nanCount;
      facts.sanitizedTexels = env.input.sanitizedValues;
      facts.glRenderer = context.info().renderer;
      facts.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out.colour.metadata = r::renderMetadata(loaded[k], s, facts);
      r::writeRenderOutputs(exports[k], out.colour, variance ? &out.variance : nullptr, exposure);
      if (!quiet) {
        const double sps = run.renderSeconds > 0 ? out.samples / run.renderSeconds : 0;
        std::cerr << tool << ": " << exports[k].string() << ": " << r::modeName(s.mode) << ", "
                  << out.colour.metadata["brdfibl:spp"] << " spp, " << run.renderSeconds << " s render, " << sps / 1e6
                  << " M object samples/s, " << out.nanCount << " NaN\n";
      }
    }
    return 0;
  });
}
