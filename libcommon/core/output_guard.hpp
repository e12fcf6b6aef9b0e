#pragma once
// No output may replace one of the command's own inputs, and no two outputs
// of one command may be the same file: `latlong2cube x.exr -o x.exr` would
// otherwise leave a cube where the map was, with exit 0. The inputs are the
// files opened through core/input_file and the paths command lines declare as
// inputs (cli/file_options); every AtomicOutput checks its target here, and
// declared outputs are checked before any work.
#include <cstdint>
#include <filesystem>
#include <string>

namespace ibl {

// Off until a tool turns it on (cli/tool_main's configureApp): a program that uses the
// library otherwise, such as the unit tests, may read and rewrite one file at will.
void guardOutputs(bool on);

// Records a file as an input of this process (device and inode when it exists, and its resolved path).
void noteInput(const std::filesystem::path& path);
void noteInput(const std::filesystem::path& path, std::uint64_t device, std::uint64_t inode);

// ToolError (usage exit) naming the output when it is the same file as an input (same device and
// inode) or resolves to an input's path (an output that does not exist yet, a '..' or a symlink).
void refuseOverwritingInput(const std::filesystem::path& output);

// refuseOverwritingInput, and a ToolError when another output declared before (for `owner`, named in
// the message: an option, a BRDF) is the same file.
void declareOutput(const std::filesystem::path& output, const std::string& owner);

// The input this process opened last ("" when none or the guard is off): what an error with no
// file of its own, out of memory, names.
std::string lastInputName();

// Forgets every input and output (tests).
void forgetInputsAndOutputs();

}  // namespace ibl
