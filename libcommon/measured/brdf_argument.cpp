#include "measured/brdf_argument.hpp"

#include "brdf/brdf_file.hpp"
#include "core/error.hpp"

namespace ibl::measured {

brdf::CompiledBrdf loadBrdfArgument(const std::string& path, const std::vector<std::string>& overrides,
                                    const MeasuredOptions& measured, bool quiet) {
  if (isMeasuredPath(path)) {
    if (!overrides.empty())
      throw ToolError(path, "--param " + overrides.front() + ": measured data have no parameters", kExitUsage);
    return loadMeasuredBrdf(path, measured, quiet);
  }
  brdf::CompiledBrdf b = brdf::loadBrdf(path);
  if (overrides.empty()) return b;
  brdf::BrdfFile file;
  file.displayName = b.displayName;
  file.parameters = b.parameters;
  for (const auto& a : overrides) brdf::applyOverride(file, a);
  b.parameters = file.parameters;
  b.overrides.insert(b.overrides.end(), overrides.begin(), overrides.end());
  return b;
}

}  // namespace ibl::measured
