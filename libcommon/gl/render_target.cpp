#include "gl/render_target.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "gl/errors.hpp"

namespace ibl::gl {

FloatRenderTarget::FloatRenderTarget(int width, int height, int attachments)
    : width_(width), height_(height), fbo_(Framebuffer::create()) {
  // The driver's limits, asked before allocating: a texture side, and the
  // viewport (a draw outside it would silently leave pixels unrendered).
  GLint maxSize = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    throw ToolError("", "render target " + size + " is outside 1.." + std::to_string(maxSize) +
                            " (the driver's GL_MAX_TEXTURE_SIZE)");
  if (width > viewport[0] || height > viewport[1])
    throw ToolError("", "render target " + size + " is larger than the driver's GL_MAX_VIEWPORT_DIMS " +
                            std::to_string(viewport[0]) + "x" + std::to_string(viewport[1]));
  checkGlError("before creating a render target");
  GLint maxAttachments = 0;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxAttachments);
  if (attachments < 1 || attachments > maxAttachments)
    throw ToolError("", "render target with " + std::to_string(attachments) + " attachments: the driver allows 1.." +
                            std::to_string(maxAttachments));
  std::vector<GLenum> drawBuffers;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  for (int k = 0; k < attachments; ++k) {
    textures_.push_back(Texture::create());
    const GLuint texture = textures_.back().id();
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      glBindTexture(GL_TEXTURE_2D, 0);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      const double mb = 16.0 * width * height / (1024.0 * 1024.0);
      throw ToolError("", glErrorName(e) + (e == GL_OUT_OF_MEMORY ? ": the GPU has no room for " : " creating ") +
                              "an RGBA32F render target " + size + " (attachment " + std::to_string(k + 1) + " of " +
                              std::to_string(attachments) + ", " + std::to_string(static_cast<long long>(mb)) +
                              " MB each); use a smaller image");
    }
    // Nearest and one level: the target is read texel for texel, never filtered.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + k, GL_TEXTURE_2D, texture, 0);
    drawBuffers.push_back(GL_COLOR_ATTACHMENT0 + k);
  }
  glDrawBuffers(attachments, drawBuffers.data());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw ToolError("", "RGBA32F framebuffer " + size + " incomplete (status 0x" + hex(status) + ")");
  checkGlError("creating a render target");
}

void FloatRenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

void FloatRenderTarget::clear(float r, float g, float b, float a) const {
  bind();
  const GLfloat colour[4] = {r, g, b, a};
  for (int k = 0; k < attachments(); ++k) glClearBufferfv(GL_COLOR, k, colour);
}

void FloatRenderTarget::readGlRows(int attachment, float* out) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, out);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  checkGlError("reading back a render target");
}

std::vector<float> FloatRenderTarget::readRgba(int attachment) const {
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<float> gl(row * height_), out(row * height_);
  readGlRows(attachment, gl.data());
  // GL row 0 is the bottom of the image; ours is the top.
  for (int y = 0; y < height_; ++y)
    std::copy_n(gl.begin() + static_cast<std::ptrdiff_t>(row * (height_ - 1 - y)), row,
                out.begin() + static_cast<std::ptrdiff_t>(row * y));
  return out;
}

Image FloatRenderTarget::readImage(int attachment) const {
  Image image(width_, height_, 4);
  const std::vector<float> rgba = readRgba(attachment);
  std::copy(rgba.begin(), rgba.end(), image.pixels.begin());
  return image;
}

}  // namespace ibl::gl
