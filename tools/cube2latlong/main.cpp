// cube2latlong: a cube map of any layout back to a lat-long map.
#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/cube_to_latlong.hpp"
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
  std::string compression = ibl::kDefaultExrCompression;
  bool half = false;
  app.add_option("input", input, "cube file written by latlong2cube (a '%' in the name for faces)")->required();
  app.add_option("-o,--output", output, "lat-long file to write")->required();
  app.add_option("--width", width, "output width, even (default 4 x face size)")->check(CLI::Range(2, 1 << 30));
  app.add_flag("--half", half, "write half floats instead of float32");
  app.add_option("--compression", compression, "EXR compression, lossless: none, zip, zips, piz, rle (default)")
      ->check(CLI::IsMember(ibl::losslessExrCompressions()));
  app.add_option("--threads", threads, "worker threads (default: every core)")->check(CLI::Range(0, 1024));
  ibl::addAllowHugeFlag(app);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    if (width % 2 != 0) throw ibl::ToolError("", "--width must be even (the height is width / 2)", ibl::kExitUsage);
    const ibl::CubeMap cube = ibl::readCube(input);
    const int W = width > 0 ? width : 4 * cube.faceSize;
    ibl::limits::check(ibl::limits::kLatlongWidth, W,
                       width > 0 ? "--width " + std::to_string(W)
                                 : "the default width 4 x face size = " + std::to_string(W) + " (give --width)");
    ibl::Image latlong = ibl::cubeToLatlong(cube, W, threads);
    latlong.metadata["brdfibl:projection"] = "latlong";
    ibl::WriteOptions options;
    options.half = half;
    options.compression = compression;
    ibl::writeImage(output, latlong, options);
    return 0;
  });
}
