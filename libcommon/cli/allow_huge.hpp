#pragma once
// --allow-huge: the same override of core/limits on every tool that has a limit.
#include <CLI/CLI.hpp>

namespace ibl {

// Adds --allow-huge to app (or a subcommand); when given, it lifts core/limits for the process.
void addAllowHugeFlag(CLI::App& app);

}  // namespace ibl
