#pragma once
// Which options of a command line name files it reads and files it writes, so
// that, right after parsing and before any work, no output is one of the
// inputs (the same device and inode, or the same resolved path) and no two
// outputs are the same file (core/output_guard). Every tool declares its file
// options through these.
#include <CLI/CLI.hpp>

namespace ibl {

CLI::Option* inputFile(CLI::Option* option);   // each value given is a file the command reads
CLI::Option* outputFile(CLI::Option* option);  // each value given is a file the command writes

// Notes every input given, then declares every output given; ToolError (usage) on a clash.
// parseCommandLine calls it after a successful parse.
void checkFileOptions();

}  // namespace ibl
