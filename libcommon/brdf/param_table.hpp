#pragma once
// Human and JSON views of a compiled BRDF: the parameter table, the summary
// brdf-compile --json prints, and compiling every mode to catch GLSL errors.
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"

namespace ibl::brdf {

std::string parametersTable(const std::vector<Parameter>& parameters);
std::string parametersJson(const std::vector<Parameter>& parameters);
std::string summaryJson(const CompiledBrdf& brdf, const std::string& checkJson);

// Links the library with shaders/brdf/compile_probe.frag and with every render
// mode under shaders/render/; a GLSL error throws at the .brdf line. Returns the
// mode files compiled. Needs a current GL context.
std::vector<std::string> compileAllModes(const CompiledBrdf& brdf);

}  // namespace ibl::brdf
