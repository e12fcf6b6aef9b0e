// brdf-tabulate: an analytic .brdf (with --param) tabulated on the GL driver
// into a MERL .binary file, its measured twin (docs/measured-brdfs.md).
#include <CLI/CLI.hpp>

#include "cli/tool_main.hpp"
#include "core/error.hpp"
#include "gl/context.hpp"
#include "measured/merl_table.hpp"
#include "measured/tabulate.hpp"
#include "render/brdf_loading.hpp"

int main(int argc, char** argv) {
  const std::string tool = "brdf-tabulate";
  CLI::App app{
      "Evaluates an analytic BRDF (.brdf or .brdfc) on the GL driver into a MERL isotropic table\n"
      "(.binary: 90 x 90 x 180 cells of theta_h, theta_d, phi_d, each the mean over supersample^3\n"
      "points, phi_h = 0: an anisotropic BRDF loses its anisotropy) or an MIT CSAIL anisotropic\n"
      "table (.dat: --mit-dims cells of theta_in, theta_out, phi_diff, phi_in, supersample^4 points)."};
  ibl::configureApp(app, tool);
  std::string input, output;
  std::vector<std::string> params;
  int sub = 2;
  ibl::inputFile(app.add_option("input", input, "the analytic BRDF (.brdf or .brdfc)")->required());
  ibl::outputFile(app.add_option("-o,--output", output, "the table to write (.binary)")->required());
  app.add_option("--param", params, "override a parameter: name=value (float, 0/1, or r,g,b)")->take_all();
  app.add_option("--supersample", sub, "points per cell and axis (1 to 16; 1 to 8 for .dat)")->capture_default_str();
  std::string mitDims = "45,45,180,90";
  app.add_option("--mit-dims", mitDims, ".dat: bins of theta_in,theta_out,phi_diff,phi_in")->capture_default_str();
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;
  return ibl::runGuarded(tool, [&] {
    const bool mit = output.ends_with(".dat");
    if (!mit && !output.ends_with(".binary"))
      throw ibl::ToolError(output, "the output must end in .binary (MERL) or .dat (MIT anisotropic)", ibl::kExitUsage);
    const ibl::measured::MitDims dims = ibl::measured::parseMitDims(mitDims);
    if (ibl::measured::isMeasuredPath(input))
      throw ibl::ToolError(input, "is measured data already; give an analytic .brdf", ibl::kExitUsage);
    const ibl::brdf::CompiledBrdf brdf = ibl::render::loadRenderBrdf(input, params);
    ibl::gl::Context context;
    if (mit)
      ibl::measured::writeMitFile(output, dims, ibl::measured::tabulateMit(brdf, dims, sub));
    else
      ibl::measured::writeMerlFile(output, ibl::measured::tabulateMerl(brdf, sub));
    return 0;
  });
}
