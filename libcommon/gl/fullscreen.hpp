#pragma once
// One triangle covering the whole viewport, for per-pixel passes. Pair it with
// shaders/gl/fullscreen.vert, which makes the vertices from gl_VertexID, so no
// vertex buffer is needed; a core profile still insists on a bound VAO.
#include "gl/objects.hpp"

namespace ibl::gl {

class FullscreenTriangle {
 public:
  FullscreenTriangle() : vao_(VertexArray::create()) {}
  // Draws with whatever program, framebuffer and state are current.
  void draw() const {
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }

 private:
  VertexArray vao_;
};

// The vertex shader every full-screen pass uses, under shaders/.
inline constexpr const char* kFullscreenVertexShader = "gl/fullscreen.vert";

}  // namespace ibl::gl
