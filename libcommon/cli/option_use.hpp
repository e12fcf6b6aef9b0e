#pragma once
// An option given where it does nothing is an error, not a silent no-op: the
// user meant something by it (--mis-heuristic outside mis, --fov with the
// orthographic camera). One line, a usage exit.
#include <initializer_list>
#include <string>

#include <CLI/CLI.hpp>

namespace ibl {

// When used is false, ToolError (usage) for the first of options that was given:
// "<option> <why>", e.g. why = "is for the mis mode".
void refuseUnlessUsed(const CLI::App& app, bool used, std::initializer_list<const char*> options,
                      const std::string& why);

}  // namespace ibl
