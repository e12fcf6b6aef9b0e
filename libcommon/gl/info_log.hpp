#pragma once
// Driver compile logs mapped back to real files. Understands
//   Mesa:        0:12(5): error: `x' undeclared
//   NVIDIA:      0(12) : error C1008: undefined variable "x"
//   AMD, Intel:  ERROR: 0:12: 'x' : undeclared identifier
// where the first number is the GLSL source-string number set by #line. The
// file is taken from the line number instead (see kLinesPerSourceString), as
// Mesa does not always report the right string number.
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
// (line decoded into names[line / kLinesPerSourceString] and its real line);
// other non-empty lines kept as they are.
std::string mapInfoLog(const std::string& log, const std::vector<std::string>& stringNames);

}  // namespace ibl::gl
