#include "render/montecarlo/mis_cost_model.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/data_paths.hpp"
#include "core/error.hpp"

namespace ibl::render {

namespace {

constexpr const char* kStoredModels = "calibration/mis-cost.txt";

bool parseCost(std::string_view text, double& v) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  return !text.empty() && r.ec == std::errc() && r.ptr == end && v >= 0.01 && v <= 100;
}

// "C" or "brdf=C[,env-is=E][,brdf-is=B]"; false on anything else.
bool parseModel(std::string_view text, MisSampleCost& cost) {
  cost = MisSampleCost{};
  if (text.find('=') == std::string_view::npos) {
    if (!parseCost(text, cost.brdf)) return false;
    cost.brdfProgram = cost.brdf;
    return true;
  }
  bool brdf = false, brdfProgram = false;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    if (comma != std::string_view::npos && text.empty()) return false;  // a trailing comma
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) return false;
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    double* field = key == "brdf"      ? &cost.brdf
                    : key == "env-is"  ? &cost.envProgram
                    : key == "brdf-is" ? &cost.brdfProgram
                                       : nullptr;
    if (!field || !parseCost(value, *field)) return false;
    brdf |= key == "brdf";
    brdfProgram |= key == "brdf-is";
  }
  if (!brdf) return false;
  if (!brdfProgram) cost.brdfProgram = cost.brdf;
  return true;
}

}  // namespace

std::string MisSampleCost::report() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "env=%.4g brdf=%.4g env-is=%.4g brdf-is=%.4g", env, brdf, envProgram, brdfProgram);
  return buf;
}

MisSampleCost parseMisCost(const std::string& text) {
  MisSampleCost cost;
  if (!parseModel(text, cost))
    throw ToolError("",
                    "--mis-cost must be C or brdf=C[,env-is=E][,brdf-is=B], each a number in [0.01, 100] (in "
                    "environment samples of mis), got '" +
                        text + "'",
                    kExitUsage);
  return cost;
}

MisCostModel storedMisCost(std::string_view renderer) {
  const std::filesystem::path path = dataPath(kStoredModels);
  std::ifstream in(path);
  if (!in) throw ToolError(path.string(), "cannot read the stored mis cost models");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string pattern, model, extra;
    if (!(fields >> pattern)) continue;  // blank or a comment
    MisSampleCost cost;
    if (!(fields >> model) || (fields >> extra) || !parseModel(model, cost))
      throw ToolError(path.string() + ":" + std::to_string(number),
                      "expected 'RENDERER-PATTERN brdf=C[,env-is=E][,brdf-is=B]'");
    if (pattern == "*" || renderer.find(pattern) != std::string_view::npos)
      return {cost, std::string(kStoredModels) + ": " + pattern};
  }
  return {kMisSampleCost, "built-in default"};
}

}  // namespace ibl::render
