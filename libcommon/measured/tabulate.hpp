#pragma once
// brdf-tabulate: an analytic BRDF evaluated on the GL driver into a MERL table
// (shaders/measured/tabulate_merl.frag). Needs a current GL context.
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "measured/mit_table.hpp"

namespace ibl::measured {

// kMerlCells * 3 values (rgb interleaved, f_r in 1/sr), -1 for cells wholly
// below the horizon; each the mean of the BRDF over sub^3 points of its cell.
// ToolError when the BRDF returns NaN, Inf or a negative value in some cell.
std::vector<float> tabulateMerl(const brdf::CompiledBrdf& brdf, int sub);

// The MIT anisotropic layout (mit_table.hpp) at `dims`: dims.cells() * 3 values,
// each the mean over sub^4 points of its cell; drawn in bands of rows.
std::vector<float> tabulateMit(const brdf::CompiledBrdf& brdf, const MitDims& dims, int sub);

}  // namespace ibl::measured
