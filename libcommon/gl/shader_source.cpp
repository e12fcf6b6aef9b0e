#include "gl/shader_source.hpp"

#include <algorithm>
#include <map>
#include <regex>
#include <sstream>

#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "core/file_bytes.hpp"

namespace ibl::gl {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
  return std::string(FileBytes(path.string(), "shader file").view());
}

std::string where(const std::string& name, int line) {
  return name + ":" + std::to_string(line) + ": ";
}

// The directives the assembler looks at, compiled once: a std::regex built for every line
// of every file was most of a program's source assembly (~10 ms of the convolution's planning).
const std::regex& includeDirective() {
  static const std::regex re(R"(^\s*#\s*include\b.*)");
  return re;
}
const std::regex& versionDirective() {
  static const std::regex re(R"(^\s*#\s*version\b.*)");
  return re;
}
// Both need a '#': the lines without one (nearly all) skip the regex.
bool isDirective(const std::string& line, const std::regex& directive) {
  return line.find('#') != std::string::npos && std::regex_match(line, directive);
}
const std::regex& includeLine() {
  static const std::regex re(R"re(^\s*#\s*include\s+"([^"]+)"\s*(//.*)?\r?$)re");
  return re;
}

}  // namespace

ShaderSource& ShaderSource::addFile(const std::string& relativePath) {
  appendFile(relativePath, "", 0);
  return *this;
}

ShaderSource& ShaderSource::addText(const std::string& displayName, int firstLine, const std::string& text) {
  chunks_.push_back({displayName, firstLine, text});
  return *this;
}

void ShaderSource::appendFile(const fs::path& relative, const std::string& fromName, int fromLine) {
  const std::string key = relative.lexically_normal().generic_string();
  const fs::path shaders = dataDir() / "shaders";
  const fs::path full = shaders / key;
  if (!fs::is_regular_file(full)) {
    if (fromName.empty()) throw ToolError(full.string(), "shader file not found");
    throw ToolError("", where(fromName, fromLine) + "cannot find include \"" + relative.generic_string() +
                            "\" (looked in " + shaders.string() + ")");
  }
  if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) {
    std::string cycle;
    for (const auto& f : stack_) cycle += f + " -> ";
    throw ToolError("", where(fromName, fromLine) + "include cycle: " + cycle + key);
  }
  if (!included_.insert(key).second) return;  // already in this source
  stack_.push_back(key);

  const std::string name = full.string();
  std::istringstream in(readText(full));
  std::string line, chunk;
  int lineNo = 0, chunkStart = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!isDirective(line, includeDirective())) {
      chunk += line + "\n";
      continue;
    }
    std::smatch m;
    if (!std::regex_match(line, m, includeLine()))
      throw ToolError("", where(name, lineNo) + "expected #include \"file\" (a path relative to shaders/)");
    if (!chunk.empty()) chunks_.push_back({name, chunkStart, chunk});
    chunk.clear();
    appendFile(m[1].str(), name, lineNo);
    chunkStart = lineNo + 1;
  }
  if (!chunk.empty()) chunks_.push_back({name, chunkStart, chunk});
  stack_.pop_back();
}

AssembledSource assembleSource(const std::vector<SourceChunk>& chunks) {
  AssembledSource out;
  std::map<std::string, int> numbers;
  std::string version = "#version 410 core", body;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    const SourceChunk& chunk = chunks[c];
    auto [it, fresh] = numbers.try_emplace(chunk.displayName, static_cast<int>(out.stringNames.size()));
    if (fresh) out.stringNames.push_back(chunk.displayName);
    if (chunk.firstLine < 1 || chunk.firstLine >= kLinesPerSourceString / 2)
      throw ToolError("", chunk.displayName + ": first line " + std::to_string(chunk.firstLine) + " out of range");
    if (it->second >= 2000) throw ToolError("", "more than 2000 source files in one shader");
    const int encoded = it->second * kLinesPerSourceString + chunk.firstLine;
    body += "#line " + std::to_string(encoded) + " " + std::to_string(it->second) + "\n";

    // #version must precede everything but comments: lift it to the top and
    // leave an empty line so the lines below keep their numbers.
    std::istringstream in(chunk.text);
    std::string line;
    int lineNo = chunk.firstLine;
    for (; std::getline(in, line); ++lineNo) {
      if (isDirective(line, versionDirective())) {
        if (c != 0)
          throw ToolError("", where(chunk.displayName, lineNo) + "#version is only allowed in the first file");
        version = line;
        line.clear();
      }
      body += line + "\n";
    }
  }
  out.text = version + "\n" + body;
  if (out.stringNames.empty()) out.stringNames.push_back("<empty>");
  return out;
}

}  // namespace ibl::gl
