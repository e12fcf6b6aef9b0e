#include "gl/info_log.hpp"

#include <regex>
#include <sstream>

#include "gl/shader_source.hpp"

namespace ibl::gl {

std::optional<LogMessage> parseLogLine(const std::string& line) {
  static const std::regex mesa(R"(^\s*(\d+):(\d+)\(\d+\):\s*((?:[a-z]+ )*(?:error|warning)):\s*(.*?)\s*$)");
  static const std::regex nvidia(
      R"(^\s*(\d+)\((\d+)\)\s*:\s*((?:error|warning|fatal error)(?: [A-Z]\d+)?)\s*:\s*(.*?)\s*$)");
  static const std::regex other(R"(^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*?)\s*$)");
  std::smatch m;
  if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia))
    return LogMessage{std::stoi(m[1].str()), std::stoi(m[2].str()), m[3].str(), m[4].str()};
  if (std::regex_match(line, m, other)) {
    const std::string severity = m[1].str() == "ERROR" ? "error" : "warning";
    return LogMessage{std::stoi(m[2].str()), std::stoi(m[3].str()), severity, m[4].str()};
  }
  return std::nullopt;
}

std::string mapInfoLog(const std::string& log, const std::vector<std::string>& stringNames) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (auto msg = parseLogLine(line)) {
      const int index = msg->line / kLinesPerSourceString;
      const int realLine = msg->line % kLinesPerSourceString;
      const bool known = index < static_cast<int>(stringNames.size());
      const std::string name = known ? stringNames[index] : "<source " + std::to_string(index) + ">";
      line = name + ":" + std::to_string(realLine) + ": " + msg->severity + ": " + msg->text;
    }
    out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

}  // namespace ibl::gl
