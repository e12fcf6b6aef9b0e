// latlong2cube: a lat-long EXR/HDR/PFM map to a filtered cube map.
#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/exr_write_options.hpp"
#include "cli/step_timer.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/cube_to_latlong.hpp"
#include "envmap/environment_input.hpp"
#include "envmap/latlong_to_cube.hpp"
#include "envmap/reconstruction.hpp"
#include "image/image_io.hpp"

int main(int argc, char** argv) {
  const std::string tool = "latlong2cube";
  CLI::App app{
      "Converts a lat-long (equirectangular) environment map into a cube map.\n"
      "Each cube texel averages its footprint on the sphere (solid-angle weighted, with at\n"
      "least two sub-samples per source texel), so shrinking does not alias and the\n"
      "sphere's integral is kept. Default face size: the smallest multiple of 8 >= W/pi,\n"
      "so a texel at a face centre is no larger than a source texel on the equator."};
  ibl::configureApp(app, tool);
  std::string input, output, layoutName = "strip", reconstruction = "bilinear";
  int faceSize = 0, threads = 0;
  ibl::WriteOptions write;
  bool sanitize = false, verbose = false;
  ibl::inputFile(app.add_option("input", input, "lat-long map (EXR, HDR, PFM), twice as wide as high")->required());
  ibl::outputFile(app.add_option("-o,--output", output, "cube file to write; the faces layout needs a '%' in the name")
                      ->required());
  app.add_option("--face-size", faceSize, "face size in texels (default from the input width)")->check(ibl::atLeast(1));
  app.add_option("--layout", layoutName, "strip (6F x F), hcross (4F x 3F), vcross (3F x 4F) or faces")
      ->check(CLI::IsMember({"strip", "hcross", "vcross", "faces"}));
  app.add_option("--reconstruction", reconstruction,
                 "what each texel averages over its footprint: the map's bilinear reconstruction (default)\n"
                 "or box, the map as piecewise constant (docs/conventions.md)")
      ->check(CLI::IsMember(ibl::reconstructionNames()));
  ibl::addExrWriteOptions(app, write);
  app.add_option("--threads", threads, "worker threads (default: every core)")->check(ibl::between(0, 1024));
  app.add_flag("--sanitize", sanitize, "set NaN, Inf and negative texels to zero instead of failing");
  app.add_flag("-v,--verbose", verbose, "print the time of each step on stderr");
  ibl::addAllowHugeFlag(app);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    const auto layout = *ibl::parseLayout(layoutName);
    if (layout == ibl::CubeLayout::Faces && output.find('%') == std::string::npos)
      throw ibl::ToolError(output, "the faces layout needs a '%' in the output name", ibl::kExitUsage);
    ibl::refuseExrOptionsUnlessExr(app, output);
    ibl::StepTimer timer(tool, verbose);
    ibl::LatlongInput in = ibl::readLatlong(input, sanitize);
    timer.step("read " + input);
    if (in.sanitizedValues > 0)
      ibl::reportNote(
          tool, input + ": set " + std::to_string(in.sanitizedValues) + " NaN, Inf or negative channel values to zero");
    const int F = faceSize > 0 ? faceSize : ibl::defaultFaceSize(in.rgb.width);
    const ibl::CubeMap cube = ibl::latlongToCube(in.rgb, F, threads, *ibl::parseReconstruction(reconstruction));
    timer.step("converted to face size " + std::to_string(F) + " (" + reconstruction + ")");
    ibl::writeCube(output, cube, layout, write);
    timer.step("wrote " + output);
    return 0;
  });
}
