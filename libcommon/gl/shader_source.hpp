#pragma once
// GLSL source assembled from chunks, so driver messages can name the real file
// and line. A chunk is (display name, first line, text): a shader file, the
// part of one between two #include lines, or text from memory such as a
// user's BRDF (named after its .brdf file, starting at its own line).
//
// Files live under the data folder's shaders/; `#include "x.glsl"` (a whole
// line) is resolved relative to shaders/, each file at most once per source
// (like #pragma once), and an include cycle or a missing file is an error
// naming the including file and line.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace ibl::gl {

struct SourceChunk {
  std::string displayName;  // what messages call it: a path, or "user.brdf"
  int firstLine = 1;        // line number of the text's first line
  std::string text;
};

class ShaderSource {
 public:
  ShaderSource() = default;
  // Shorthand for ShaderSource().addFile(relativePath).
  explicit ShaderSource(const std::string& relativePath) { addFile(relativePath); }

  // A file under shaders/ (e.g. "gl/fullscreen.vert"), includes resolved.
  ShaderSource& addFile(const std::string& relativePath);
  // Text from memory; its first line is numbered firstLine in messages.
  ShaderSource& addText(const std::string& displayName, int firstLine, const std::string& text);

  const std::vector<SourceChunk>& chunks() const { return chunks_; }

 private:
  void appendFile(const std::filesystem::path& relative, const std::string& fromName, int fromLine);

  std::vector<SourceChunk> chunks_;
  std::set<std::string> included_;  // files already in, by path relative to shaders/
  std::vector<std::string> stack_;  // files being expanded, to catch cycles
};

struct AssembledSource {
  std::string text;                      // what the driver compiles
  std::vector<std::string> stringNames;  // GLSL source-string number -> display name
};

// Driver line numbers carry the source-string number too: line = N * this + real line.
// Mesa's compiler reports many errors with source string 0 whatever #line said
// (its parser's location merge drops the string number), but it keeps lines.
inline constexpr int kLinesPerSourceString = 1000000;

// Puts the `#version` line first (it must be in the first chunk; "#version 410 core"
// when there is none) and every chunk after `#line <N * kLinesPerSourceString +
// firstLine> <N>`, N the display name's source-string number, so a reported line
// alone gives back the file and its real line.
AssembledSource assembleSource(const std::vector<SourceChunk>& chunks);

}  // namespace ibl::gl
