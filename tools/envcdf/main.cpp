// envcdf: builds, inspects and samples the environment's importance distribution (docs/envcdf.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/allow_huge.hpp"
#include "cli/step_timer.hpp"
#include "cli/tool_main.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "envmap/env_distribution.hpp"
#include "envmap/env_distribution_file.hpp"
#include "envmap/env_distribution_report.hpp"
#include "envmap/env_pdf_image.hpp"
#include "envmap/environment_cube_input.hpp"
#include "envmap/reconstruction.hpp"
#include "gl/context.hpp"
#include "gl/env_sampling.hpp"
#include "image/image_io.hpp"

namespace {

const std::string kTool = "envcdf";

void writeSamplesCsv(const std::string& path, const std::vector<ibl::gl::GpuEnvSample>& samples) {
  std::string csv = "sample,face,i,j,x,y,z,pdf\n";
  char line[256];
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const ibl::EnvSample& e = samples[s].sample;
    const int n = std::snprintf(line, sizeof line, "%zu,%d,%d,%d,%.9g,%.9g,%.9g,%.9g\n", s, e.face, e.i, e.j,
                                e.direction.x, e.direction.y, e.direction.z, e.pdf);
    csv.append(line, static_cast<std::size_t>(n));
  }
  ibl::writeFileAtomically(path, {csv}, "the samples file");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Builds the environment map's importance distribution (a Vose alias table over every cube\n"
      "texel, exact for any dynamic range) into a cache file, and inspects or samples it."};
  ibl::configureApp(app, kTool);
  app.require_subcommand(1);

  std::string input, output, weighting = "luminance", reconstruction;
  int faceSize = 0, threads = 0;
  bool compensation = false, sanitize = false, verbose = false, json = false;
  std::uint32_t count = 0, seed = 0;
  int width = 0;

  CLI::App* build = app.add_subcommand("build", "build a distribution from a cube file or a lat-long map");
  ibl::inputFile(build->add_option("input", input, "cube file (any layout; '%' in the name for faces) or lat-long map")
                     ->required());
  ibl::outputFile(build->add_option("-o,--output", output, "distribution file to write (.envcdf)")->required());
  build->add_option("--weight", weighting, "texel measure: luminance (Rec.709 Y), average or max of R, G, B")
      ->check(CLI::IsMember({"luminance", "average", "max"}));
  build->add_flag("--mis-compensation", compensation,
                  "subtract the mean and clamp at zero (Karlik et al. 2019); for the mis mode only");
  build->add_option("--face-size", faceSize, "face size for a lat-long input (default as latlong2cube)")
      ->check(ibl::atLeast(1));
  build
      ->add_option("--reconstruction", reconstruction,
                   "bilinear (default) or box, for a lat-long input as latlong2cube")
      ->check(CLI::IsMember(ibl::reconstructionNames()));
  build->add_flag("--sanitize", sanitize, "set NaN, Inf and negative texels to zero instead of failing");
  build->add_option("--threads", threads, "worker threads (default: every core)")->check(ibl::between(0, 1024));
  build->add_flag("-v,--verbose", verbose, "print the time of each step on stderr");

  CLI::App* info = app.add_subcommand("info", "print a distribution file's header");
  ibl::inputFile(info->add_option("file", input, "distribution file")->required());
  info->add_flag("--json", json, "print JSON instead of text");
  info->add_flag("-v,--verbose", verbose, "print the time taken to load and check the file on stderr");

  CLI::App* sample = app.add_subcommand("sample", "draw samples on the GL driver, as the renderer does");
  ibl::inputFile(sample->add_option("file", input, "distribution file")->required());
  sample->add_option("--count", count, "number of samples")->required()->check(ibl::atLeast(1));
  sample->add_option("--seed", seed, "random seed (sample s uses key (0, 0, s, seed))");
  ibl::outputFile(sample->add_option("-o,--output", output, "CSV to write: sample,face,i,j,x,y,z,pdf")->required());

  CLI::App* pdf = app.add_subcommand("pdf-image", "write the pdf (1/sr) as a lat-long image");
  ibl::inputFile(pdf->add_option("file", input, "distribution file")->required());
  ibl::outputFile(pdf->add_option("-o,--output", output, "image to write (EXR)")->required());
  pdf->add_option("--width", width, "image width (default 4 x face size, but at most 8192)")
      ->check(ibl::between(2, 1 << 30));

  for (CLI::App* sub : {build, sample, pdf}) ibl::addAllowHugeFlag(*sub);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(kTool, [&] {
    if (build->parsed()) {
      ibl::StepTimer timer(kTool, verbose);
      ibl::EnvironmentCube env =
          ibl::readEnvironmentCube(input, faceSize, sanitize, threads, ibl::parseReconstruction(reconstruction));
      timer.step("read " + input);
      if (env.sanitizedValues > 0)
        ibl::reportNote(kTool, input + ": set " + std::to_string(env.sanitizedValues) +
                                   " NaN, Inf or negative channel values to zero");
      ibl::EnvBuildOptions options{*ibl::parseWeighting(weighting), compensation, threads};
      ibl::EnvDistribution dist = ibl::buildEnvDistribution(env.cube, input, options);
      if (env.fromLatlong) dist.info.buildOptions += " --face-size " + std::to_string(env.cube.faceSize);
      if (env.fromLatlong && env.cube.reconstruction == ibl::Reconstruction::Box)
        dist.info.buildOptions += " --reconstruction box";
      if (sanitize) dist.info.buildOptions += " --sanitize";
      timer.step("built the distribution");
      ibl::writeEnvDistribution(output, dist);
      timer.step("wrote " + output);
      if (dist.info.uniformFallback())
        ibl::reportNote(kTool, input + ": the map has no power; sampling falls back to uniform directions");
      return 0;
    }
    ibl::StepTimer timer(kTool, verbose);
    const ibl::EnvDistribution dist = ibl::readEnvDistribution(input);
    timer.step("loaded " + input);
    if (info->parsed()) {
      const auto bytes = std::filesystem::file_size(input);
      std::cout << (json ? ibl::envInfoJson(dist.info, input, bytes) : ibl::envInfoText(dist.info, input, bytes));
      return 0;
    }
    if (sample->parsed()) {
      ibl::limits::check(ibl::limits::kSampleCount, count, "--count " + std::to_string(count));
      const ibl::gl::Context context;
      writeSamplesCsv(output, ibl::gl::drawEnvSamples(dist, count, seed));
      return 0;
    }
    if (width % 2 != 0) throw ibl::ToolError(output, "--width must be even (a lat-long map is 2:1)", ibl::kExitUsage);
    const int w = width > 0 ? width : std::min(8192, 4 * dist.info.faceSize);
    ibl::limits::check(ibl::limits::kLatlongWidth, w, "--width " + std::to_string(w));
    ibl::writeImage(output, ibl::envPdfLatlong(dist, std::max(w, 2), 0));
    return 0;
  });
}
