#pragma once
// Small string helpers shared by the I/O code (header-only: the OpenImageIO
// plug-in, built apart from libcommon, uses them too).
#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

namespace ibl {

// ".EXR" -> ".exr": formats are chosen by extension, whatever its case.
inline std::string lowerExtension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Library messages can span lines; ours are one line (CONVENTIONS).
inline std::string firstLine(std::string message) {
  const auto nl = message.find('\n');
  if (nl != std::string::npos) message.resize(nl);
  return message.empty() ? "unknown error" : message;
}

// What a library's exception says, in one line; std::bad_alloc's what() is a type name.
inline std::string libraryMessage(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
  return firstLine(e.what());
}

}  // namespace ibl
