#include "gl/program.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/info_log.hpp"

namespace ibl::gl {

namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.c_str();
}

std::string stageName(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER:
      return "vertex";
    case GL_FRAGMENT_SHADER:
      return "fragment";
    case GL_GEOMETRY_SHADER:
      return "geometry";
    default:
      return "shader";
  }
}

}  // namespace

Shader compileShader(GLenum stage, const ShaderSource& source) {
  const AssembledSource assembled = assembleSource(source.chunks());
  Shader shader = Shader::create(stage);
  const char* text = assembled.text.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string mapped = mapInfoLog(shaderLog(shader.id()), assembled.stringNames);
    if (mapped.empty()) mapped = assembled.stringNames.front() + ": " + stageName(stage) + " shader failed to compile";
    throw ToolError("", mapped);
  }
  return shader;
}

ShaderProgram::ShaderProgram(std::string name, const std::vector<ShaderStage>& stages)
    : name_(std::move(name)), program_(Program::create()) {
  std::vector<Shader> shaders;
  for (const ShaderStage& s : stages) {
    shaders.push_back(compileShader(s.stage, s.source));
    glAttachShader(program_.id(), shaders.back().id());
  }
  glLinkProgram(program_.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
  // Detached shaders are freed with their owners below; the program keeps the binary.
  for (const Shader& s : shaders) glDetachShader(program_.id(), s.id());
  if (!ok) {
    std::string log = programLog(program_.id());
    while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
    throw ToolError("", name_ + ": link error: " + (log.empty() ? "(no log)" : log));
  }
  checkGlError("building program " + name_);
}

GLint ShaderProgram::requireUniform(const char* uniformName) const {
  const GLint location = uniform(uniformName);
  if (location < 0)
    throw ToolError("", name_ + ": no active uniform " + uniformName + " (unused uniforms are optimised away)");
  return location;
}

ShaderProgram loadProgram(const std::string& vertexFile, const std::string& fragmentFile) {
  return ShaderProgram(vertexFile + " + " + fragmentFile, {{GL_VERTEX_SHADER, ShaderSource(vertexFile)},
                                                           {GL_FRAGMENT_SHADER, ShaderSource(fragmentFile)}});
}

}  // namespace ibl::gl
