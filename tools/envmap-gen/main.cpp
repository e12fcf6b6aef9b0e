// envmap-gen: writes the synthetic lat-long maps shipped in envmaps/.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/output_guard.hpp"
#include "envmap/synthetic_maps.hpp"
#include "image/image_io.hpp"

int main(int argc, char** argv) {
  const std::string tool = "envmap-gen";
  CLI::App app{"Writes synthetic lat-long environment maps (float32 EXR). Maps:\n"};
  std::string footer;
  for (const auto& m : ibl::syntheticMaps()) footer += "  " + m.name + ": " + m.description + "\n";
  app.footer(footer);
  ibl::configureApp(app, tool);
  std::vector<std::string> names;
  std::string output;
  int width = 512;
  bool all = false;
  app.add_option("names", names, "maps to write (see below)");
  app.add_flag("--all", all, "write every map");
  app.add_option("-o,--output", output, "output: a file for one map, a folder (NAME.exr inside) for several")
      ->required();
  app.add_option("--width", width, "width in texels (height is half)")->check(ibl::between(2, 1 << 30));
  ibl::addAllowHugeFlag(app);
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    ibl::limits::check(ibl::limits::kLatlongWidth, width, "--width " + std::to_string(width));
    if (all)
      for (const auto& m : ibl::syntheticMaps()) names.push_back(m.name);
    if (names.empty()) throw ibl::ToolError("", "name at least one map, or pass --all", ibl::kExitUsage);
    const bool toFolder = names.size() > 1 || std::filesystem::is_directory(output);
    std::vector<std::filesystem::path> paths;
    for (const auto& name : names) {
      paths.push_back(toFolder ? std::filesystem::path(output) / (name + ".exr") : std::filesystem::path(output));
      ibl::declareOutput(paths.back(), name);  // the same name twice would write one file twice
    }
    for (std::size_t k = 0; k < names.size(); ++k) ibl::writeImage(paths[k], ibl::makeSyntheticMap(names[k], width));
    return 0;
  });
}
