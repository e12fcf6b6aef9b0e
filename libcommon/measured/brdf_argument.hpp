#pragma once
// A tool's BRDF argument, whatever it names: the one place where measured data
// and analytic files part. It lives here, above brdf/, so brdf/ never includes
// measured/.
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "measured/measured_brdf.hpp"

namespace ibl::measured {

// Measured data (.binary, .dat) load their table with `measured` and refuse
// --param overrides (a table has no parameters: a usage error). Anything else
// is brdf::loadBrdf (.brdfc read and checked, .brdf compiled now) with the
// overrides applied on top (for a .brdfc too, as on its recorded values).
brdf::CompiledBrdf loadBrdfArgument(const std::string& path, const std::vector<std::string>& overrides,
                                    const MeasuredOptions& measured = {}, bool quiet = true);

}  // namespace ibl::measured
