#pragma once
// brdf-tabulate: an analytic BRDF evaluated on the GL driver into a MERL table
// (shaders/measured/tabulate_merl.frag). Needs a current GL context.
#include <vector>

#include "brdf/compiled_brdf.hpp"

namespace ibl::measured {

// kMerlCells * 3 values (rgb interleaved, f_r in 1/sr), -1 for cells wholly
// below the horizon; each the mean of the BRDF over sub^3 points of its cell.
// ToolError when the BRDF returns NaN, Inf or a negative value in some cell.
std::vector<float> tabulateMerl(const brdf::CompiledBrdf& brdf, int sub);

}  // namespace ibl::measured
