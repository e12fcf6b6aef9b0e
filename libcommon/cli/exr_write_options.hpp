#pragma once
// --half and --compression, for the tools that write a map: options of the EXR
// writer only, so they are refused for any other output (an .hdr took them and
// ignored them).
#include <CLI/CLI.hpp>

#include "image/image_io.hpp"

namespace ibl {

// Adds --half and --compression, filling options.
void addExrWriteOptions(CLI::App& app, WriteOptions& options);

// ToolError (usage) when either was given and output is not an EXR file.
void refuseExrOptionsUnlessExr(const CLI::App& app, const std::string& output);

}  // namespace ibl
