#pragma once
// brdf-compile --check's output: the text table and the JSON object.
#include <iosfwd>
#include <string>

#include "brdf/check.hpp"

namespace ibl::brdf {

// One line per parameter set (worst over the view angles), then a verdict.
void printCheckTable(std::ostream& out, const CheckReport& report);
// The whole report as a JSON object.
std::string checkJson(const CheckReport& report);

}  // namespace ibl::brdf
