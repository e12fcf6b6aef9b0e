#pragma once
// A BRDF for brdf-render: loadBrdf (.brdf or .brdfc) with --param overrides
// applied on top (for a .brdfc too, as on its recorded values).
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "measured/measured_brdf.hpp"

namespace ibl::render {

// Measured data (.binary) take `measured` and no overrides (they have no parameters).
brdf::CompiledBrdf loadRenderBrdf(const std::string& path, const std::vector<std::string>& overrides,
                                  const measured::MeasuredOptions& measured = {}, bool quiet = true);

}  // namespace ibl::render
