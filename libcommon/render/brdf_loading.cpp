#include "render/brdf_loading.hpp"

#include "measured/brdf_argument.hpp"

namespace ibl::render {

brdf::CompiledBrdf loadRenderBrdf(const std::string& path, const std::vector<std::string>& overrides,
                                  const measured::MeasuredOptions& measuredOptions, bool quiet) {
  return measured::loadBrdfArgument(path, overrides, measuredOptions, quiet);
}

}  // namespace ibl::render
