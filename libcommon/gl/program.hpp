#pragma once
// Shader programs built from ShaderSource chunks. Compile and link failures
// throw one ToolError whose text is the driver log mapped to real files:
// `path/to/file.glsl:12: error: ...`, one line per message.
#include <string>
#include <vector>

#include "gl/objects.hpp"
#include "gl/shader_source.hpp"

namespace ibl::gl {

struct ShaderStage {
  GLenum stage;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER...
  ShaderSource source;
};

class ShaderProgram {
 public:
  // name: what link errors call the program (e.g. its file names).
  ShaderProgram(std::string name, const std::vector<ShaderStage>& stages);

  GLuint id() const { return program_.id(); }
  const std::string& name() const { return name_; }
  void use() const { glUseProgram(program_.id()); }
  // -1 when the program has no active uniform of that name (GL ignores -1).
  GLint uniform(const char* uniformName) const { return glGetUniformLocation(program_.id(), uniformName); }
  // As uniform(), but a missing uniform is a ToolError naming the program.
  GLint requireUniform(const char* uniformName) const;

 private:
  std::string name_;
  Program program_;
};

// The compiled shader, or a ToolError with the mapped log.
Shader compileShader(GLenum stage, const ShaderSource& source);

// Convenience: a vertex and a fragment file under shaders/.
ShaderProgram loadProgram(const std::string& vertexFile, const std::string& fragmentFile);

}  // namespace ibl::gl
