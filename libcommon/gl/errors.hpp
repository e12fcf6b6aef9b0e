#pragma once
// glGetError turned into ToolError, for the places where a GL failure would
// otherwise silently give a black image.
#include <string>

#include "gl/gl.hpp"

namespace ibl::gl {

std::string hex(unsigned value);
// "GL_INVALID_ENUM" and friends.
std::string glErrorName(GLenum code);
// Throws ToolError("... while <what>") when the GL error flag is set (and clears it).
void checkGlError(const std::string& what);

}  // namespace ibl::gl
