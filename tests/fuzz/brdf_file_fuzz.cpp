// The .brdf parser, the global-scope GLSL scan, the analysis of what a file
// provides and --param overrides. (The library assembly is left out: what it
// takes from the file is one uniform line per parameter; the rest is reading
// shaders/, which would make each input 50 times slower.) Top-level `#param
// name=value` lines (comments to the parser) are applied as overrides, so one
// input drives the override parser too.
#include <sstream>

#include "brdf/assembly.hpp"
#include "brdf/brdf_file.hpp"
#include "brdf/glsl_scan.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"

namespace {

void fuzzBrdfFile(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ibl::brdf::BrdfFile file = ibl::brdf::parseBrdfText("fuzz.brdf", text);
    const ibl::brdf::GlobalScan scan = ibl::brdf::scanGlobals(file);
    for (const auto& [name, line] : scan.functions) FUZZ_CHECK(!name.empty() && line >= 1);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("#param ", 0) != 0) continue;
      try {
        ibl::brdf::applyOverride(file, line.substr(7));
      } catch (const ibl::ToolError&) {
      }
    }
    for (const ibl::brdf::Parameter& p : file.parameters)
      if (p.type == ibl::brdf::ParamType::Float) FUZZ_CHECK(p.value[0] >= p.min && p.value[0] <= p.max);
    const ibl::brdf::Provided provided = ibl::brdf::analyse(file);
    FUZZ_CHECK(provided.brdfLine >= 1);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("brdf_file", fuzzBrdfFile)
