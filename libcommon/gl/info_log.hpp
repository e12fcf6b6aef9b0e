#pragma once
// Driver compile logs mapped back to real files. Understands
//   Mesa:        0:12(5): error: `x' undeclared
//   NVIDIA:      0(12) : error C1008: undefined variable "x"
//   AMD, Intel:  ERROR: 0:12: 'x' : undeclared identifier
// where the first number is the GLSL source-string number set by #line.
#include <optional>
#include <string>
#include <vector>

namespace ibl::gl {

struct LogMessage {
  int sourceString = 0;
  int line = 0;
  std::string severity;  // "error", "warning", "error C1008"...
  std::string text;
};

// One message per line of a log; std::nullopt for a line in no known format.
std::optional<LogMessage> parseLogLine(const std::string& line);

// The log with every known line rewritten as `name:line: severity: text`
// (names indexed by source-string number); other non-empty lines kept as they are.
std::string mapInfoLog(const std::string& log, const std::vector<std::string>& stringNames);

}  // namespace ibl::gl
