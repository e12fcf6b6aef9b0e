// brdf-compile: a BRDF Explorer .brdf file to a checked, compiled .brdfc cache.
#include <cstdint>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "brdf/brdfc_format.hpp"
#include "brdf/check.hpp"
#include "brdf/check_report.hpp"
#include "brdf/compiled_brdf.hpp"
#include "brdf/param_table.hpp"
#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "gl/context.hpp"
#include "measured/brdf_argument.hpp"

int main(int argc, char** argv) {
  const std::string tool = "brdf-compile";
  CLI::App app{
      "Parses a BRDF Explorer .brdf file, assembles the shaders of every render mode around it,\n"
      "compiles them on the GL driver (errors name the .brdf file's own lines) and writes the\n"
      "compiled cache that brdf-render loads. --check validates sampleBRDF/pdfBRDF on the GPU."};
  ibl::configureApp(app, tool);
  std::string input, output;
  std::vector<std::string> params;
  bool listParams = false, check = false, json = false;
  ibl::inputFile(app.add_option("input", input, "the .brdf file (or measured .binary/.dat, for --check)")->required());
  ibl::outputFile(
      app.add_option("-o,--output", output, "the .brdfc cache to write (needed unless --list-params or --check)"));
  app.add_option("--param", params, "override a parameter's value: name=value (float, 0/1, or r,g,b)")->take_all();
  app.add_flag("--list-params", listParams, "print the parameter table and exit (nothing compiled)");
  app.add_flag("--check", check, "validate the BRDF numerically on the GPU; no output is written if it fails");
  app.add_flag("--json", json, "print a JSON summary on stdout instead of text");
  std::uint32_t seed = 1;
  app.add_option("--seed", seed, "--check's random seed: another seed draws other samples, bins and views")
      ->capture_default_str();
  std::string measuredSampling = "cosine";
  app.add_option("--measured-sampling", measuredSampling,
                 "measured data (.binary): cosine, or tabulated (built from the data, cached as FILE.sampling)")
      ->capture_default_str();
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    if (output.empty() && !listParams && !check)
      throw ibl::ToolError("", "give -o FILE.brdfc (or --list-params, or --check)", ibl::kExitUsage);
    namespace m = ibl::measured;
    if (m::isMeasuredPath(input) && !output.empty())
      throw ibl::ToolError(output, "measured data have no .brdfc: brdf-render reads " + input + " itself",
                           ibl::kExitUsage);
    if (!m::isMeasuredPath(input) && app.count("--measured-sampling") > 0)
      throw ibl::ToolError(input, "--measured-sampling is for measured data (.binary, .dat)", ibl::kExitUsage);
    ibl::brdf::CompiledBrdf brdf =
        m::loadBrdfArgument(input, params, {m::parseMeasuredSampling(measuredSampling), ""}, json);
    if (listParams) {
      std::cout << (json ? ibl::brdf::parametersJson(brdf.parameters) + "\n"
                         : ibl::brdf::parametersTable(brdf.parameters));
      return 0;
    }
    ibl::gl::Context context;
    brdf.modes = ibl::brdf::compileAllModes(brdf);
    std::string checkText;
    bool passed = true;
    if (check) {
      ibl::brdf::CheckOptions options;
      options.seed = seed;
      const ibl::brdf::CheckReport report = ibl::brdf::runCheck(brdf, options);
      passed = report.passed();
      if (json) {
        checkText = ibl::brdf::checkJson(report);
      } else {
        std::ostringstream s;
        ibl::brdf::printCheckTable(s, report);
        std::cout << s.str();
      }
    }
    if (passed && !output.empty()) ibl::brdf::writeBrdfc(output, brdf);
    if (json) std::cout << ibl::brdf::summaryJson(brdf, checkText) << "\n";
    if (!passed) {
      ibl::reportError(tool, input,
                       "--check failed" + std::string(output.empty() ? "" : "; " + output + " not written"));
      return 2;
    }
    return 0;
  });
}
