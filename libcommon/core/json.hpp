#pragma once
// The one JSON string quoter of the project's reports (--json outputs, stats).
#include <string>

namespace ibl {

// s as a JSON string literal, quotes included: backslash, quote and control
// characters escaped (bytes >= 0x80 pass through, so UTF-8 stays UTF-8).
std::string jsonString(const std::string& s);

}  // namespace ibl
