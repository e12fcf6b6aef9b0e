#pragma once
// A float render target: an FBO with one or more RGBA32F colour textures of W x H
// (attachment k is fragment output location k; clear and blending cover them all).
// Readback returns row 0 at the TOP, as ibl::Image and every file store it
// (GL's row 0 is the bottom), so gl_FragCoord.y = H - 0.5 lands in row 0.
#include <vector>

#include "gl/objects.hpp"
#include "image/image.hpp"

namespace ibl::gl {

class FloatRenderTarget {
 public:
  FloatRenderTarget(int width, int height, int attachments = 1);

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint texture(int attachment = 0) const { return textures_.at(attachment).id(); }
  int attachments() const { return static_cast<int>(textures_.size()); }
  GLuint framebuffer() const { return fbo_.id(); }

  // Binds the FBO for drawing and sets the viewport to the whole target.
  void bind() const;
  void clear(float r = 0, float g = 0, float b = 0, float a = 0) const;

  // W * H * 4 floats of one attachment, row-major, row 0 at the top.
  std::vector<float> readRgba(int attachment = 0) const;
  // The same RGBA floats in GL's row order (row 0 at the bottom), into out (width x height x 4):
  // for readers that keep their own buffer.
  void readGlRows(int attachment, float* out) const;
  // The same as an RGBA ibl::Image.
  Image readImage(int attachment = 0) const;

 private:
  int width_, height_;
  std::vector<Texture> textures_;
  Framebuffer fbo_;
};

}  // namespace ibl::gl
