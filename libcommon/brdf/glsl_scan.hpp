#pragma once
// What a user's GLSL defines at global scope, found without a GLSL parser:
// comments are skipped, braces and parentheses counted, and preprocessor lines
// read for #define. Conditional compilation (#if) is not evaluated: a
// definition inside `#if 0` still counts. See docs/brdf-format.md.
#include <map>
#include <string>
#include <vector>

#include "brdf/brdf_file.hpp"

namespace ibl::brdf {

struct GlobalScan {
  std::map<std::string, int> functions;  // defined functions (with a body) -> file line
  std::map<std::string, int> names;      // global variables, constants and #defines -> file line
};

// Scans the compiled blocks in order.
GlobalScan scanGlobals(const BrdfFile& file);

}  // namespace ibl::brdf
