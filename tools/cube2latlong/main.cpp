// cube2latlong: a cube map of any layout back to a lat-long map.
#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/exr_write_options.hpp"
#include "cli/option_use.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/text.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/cube_to_latlong.hpp"
#include "envmap/environment_cube_input.hpp"
#include "image/image_io.hpp"

int main(int argc, char** argv) {
  const std::string tool = "cube2latlong";
  CLI::App app{
      "Converts a cube map (strip, hcross, vcross, or faces with a '%' pattern) into a\n"
      "lat-long map, each output texel averaging its footprint over a bilinear, seamless\n"
      "reconstruction of the cube."};
  ibl::configureApp(app, tool);
  std::string input, output;
  int width = 0, threads = 0;
  ibl::WriteOptions write;
  bool sanitize = false;
  ibl::inputFile(
      app.add_option("input", input, "cube file written by latlong2cube (a '%' in the name for faces)")->required());
  ibl::outputFile(app.add_option("-o,--output", output, "lat-long file to write")->required());
  app.add_option("--width", width, "output width, even (default 4 x face size)")->check(ibl::between(2, 1 << 30));
  ibl::addExrWriteOptions(app, write);
  app.add_option("--threads", threads, "worker threads (default: every core)")->check(ibl::between(0, 1024));
  app.add_flag("--sanitize", sanitize, "set NaN, Inf and negative texels to zero instead of failing");
  ibl::addAllowHugeFlag(app);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    if (width % 2 != 0) throw ibl::ToolError("", "--width must be even (the height is width / 2)", ibl::kExitUsage);
    ibl::refuseExrOptionsUnlessExr(app, output);
    const ibl::CheckedCube checked = ibl::readCheckedCube(input, sanitize);
    const ibl::CubeMap& cube = checked.cube;
    if (checked.sanitizedValues > 0)
      ibl::reportNote(tool, input + ": set " + std::to_string(checked.sanitizedValues) +
                                " NaN, Inf or negative channel values to zero");
    const int W = width > 0 ? width : 4 * cube.faceSize;
    ibl::limits::check(ibl::limits::kLatlongWidth, W,
                       width > 0 ? "--width " + std::to_string(W)
                                 : "the default width 4 x face size = " + std::to_string(W) + " (give --width)");
    ibl::Image latlong = ibl::cubeToLatlong(cube, W, threads);
    latlong.metadata["brdfibl:projection"] = "latlong";
    ibl::writeImage(output, latlong, write);
    return 0;
  });
}
