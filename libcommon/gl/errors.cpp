#include "gl/errors.hpp"

#include <cstdio>

#include "core/error.hpp"

namespace ibl::gl {

std::string hex(unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x", value);
  return buf;
}

std::string glErrorName(GLenum code) {
  switch (code) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error 0x" + hex(code);
  }
}

void checkGlError(const std::string& what) {
  const GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }  // the flag can hold several errors; report the first, clear the rest
  throw ToolError("", "OpenGL error " + glErrorName(first) + " while " + what);
}

}  // namespace ibl::gl
