#pragma once
// Errors that reach the user: CONVENTIONS asks for `tool: file: what is wrong`
// and a non-zero exit, never a stack trace. Code throws ToolError; the tool
// wrapper (cli/tool_main) prints it and returns its exit code.
#include <stdexcept>
#include <string>

namespace ibl {

// Exit codes shared by every tool (imgdiff adds its idiff-style codes).
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,   // bad input, failed I/O, no GL context...
  kExitUsage = 64,  // bad command line (BSD sysexits EX_USAGE)
};

class ToolError : public std::runtime_error {
 public:
  ToolError(std::string file, const std::string& what, int exitCode = kExitError)
      : std::runtime_error(what), file_(std::move(file)), exitCode_(exitCode) {}
  const std::string& file() const { return file_; }
  int exitCode() const { return exitCode_; }

 private:
  std::string file_;
  int exitCode_;
};

}  // namespace ibl
