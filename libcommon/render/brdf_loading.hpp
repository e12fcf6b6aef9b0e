#pragma once
// A BRDF for brdf-render: loadBrdf (.brdf or .brdfc) with --param overrides
// applied on top (for a .brdfc too, as on its recorded values).
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"

namespace ibl::render {

brdf::CompiledBrdf loadRenderBrdf(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace ibl::render
