#include "render/brdf_loading.hpp"

#include "brdf/brdf_file.hpp"

namespace ibl::render {

brdf::CompiledBrdf loadRenderBrdf(const std::string& path, const std::vector<std::string>& overrides) {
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

}  // namespace ibl::render
