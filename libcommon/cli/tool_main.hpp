#pragma once
// What every tool's main() shares: --version, CLI11 parsing with usage errors
// as exit 64, and ToolError reported as `tool: file: what is wrong`.
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/file_options.hpp"
#include "cli/number_checks.hpp"

namespace ibl {

// Adds --version and the usual formatting to a tool's CLI11 app.
void configureApp(CLI::App& app, const std::string& toolName);

// Parses argv. Returns nothing when the tool should go on; otherwise the exit
// code to return at once (0 after --help or --version, 64 for bad usage).
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

// Runs a tool's body, turning ToolError and other exceptions into one line on stderr;
// output the body left on stdout that cannot be written (a full disk) is an error too.
int runGuarded(const std::string& toolName, const std::function<int()>& body);

// What a tool says when memory runs out outside a reader (which names its own file); it is
// reported against the input opened last (core/output_guard's lastInputName).
std::string outOfMemoryMessage();

// Flushes stdout; ToolError("standard output", "cannot write: <reason>") when any of it failed.
void flushStandardOutput();

// Prints `tool: file: message` (or `tool: message` when file is empty) to stderr.
void reportError(const std::string& toolName, const std::string& file, const std::string& message);
// Prints `tool: message` to stderr (notes such as sanitised value counts).
void reportNote(const std::string& toolName, const std::string& message);

}  // namespace ibl
