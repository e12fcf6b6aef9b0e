#include "render/session/preview_window.hpp"
#include "render/texture_units.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "gl/errors.hpp"

namespace ibl::render {

namespace {

// A unit no render program uses, so the preview's texture never replaces the environment's.

constexpr int kMaxWindowSide = 1024;

}  // namespace

void previewWindowSize(int imageWidth, int imageHeight, int& width, int& height) {
  const double scale = std::min(1.0, static_cast<double>(kMaxWindowSide) / std::max(imageWidth, imageHeight));
  width = std::max(1, static_cast<int>(imageWidth * scale + 0.5));
  height = std::max(1, static_cast<int>(imageHeight * scale + 0.5));
}

void requirePreviewDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw ToolError("", "--preview needs a display, and DISPLAY is not set (run it under X, or without --preview)",
                    kExitUsage);
}

gl::Context openPreviewContext(int imageWidth, int imageHeight, const std::string& title) {
  requirePreviewDisplay();
  int w = 0, h = 0;
  previewWindowSize(imageWidth, imageHeight, w, h);
  try {
    return gl::Context(gl::WindowRequest{w, h, title});
  } catch (const ToolError& e) {
    throw ToolError("", std::string("--preview: no window on DISPLAY=") + std::getenv("DISPLAY") + ": " + e.what());
  }
}

PreviewWindow::PreviewWindow(gl::Window& window)
    : window_(window),
      program_(gl::loadProgram(gl::kFullscreenVertexShader, "render/lib/preview.frag")),
      texture_(gl::Texture::create()) {
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::checkGlError("creating the preview window's texture");
}

void PreviewWindow::show(const Image& image) {
  if (image.channels != 4) throw ToolError("", "preview: expected an RGBA image");
  GLint active = 0, bound = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  glActiveTexture(GL_TEXTURE0 + kPreviewUnit);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.pixels.data());
  glBindTexture(GL_TEXTURE_2D, glIsTexture(static_cast<GLuint>(bound)) ? static_cast<GLuint>(bound) : 0);
  glActiveTexture(static_cast<GLenum>(active));
  gl::checkGlError("uploading the preview image");
  hasImage_ = true;
  draw();
  window_.processEvents(0);
}

void PreviewWindow::draw() {
  if (!hasImage_) return;
  GLint framebuffer = 0, program = 0, active = 0, bound = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  int w = 0, h = 0;
  window_.framebufferSize(w, h);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glActiveTexture(GL_TEXTURE0 + kPreviewUnit);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  program_.use();
  glUniform1i(program_.uniform("ibl_uImage"), kPreviewUnit);
  glUniform2f(program_.uniform("ibl_uWindowSize"), static_cast<float>(w), static_cast<float>(h));
  glDisable(GL_BLEND);
  triangle_.draw();
  window_.swapBuffers();
  // What was bound may have been deleted since (after a render): restore only live objects.
  glBindTexture(GL_TEXTURE_2D, glIsTexture(static_cast<GLuint>(bound)) ? static_cast<GLuint>(bound) : 0);
  glActiveTexture(static_cast<GLenum>(active));
  glUseProgram(glIsProgram(static_cast<GLuint>(program)) ? static_cast<GLuint>(program) : 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER,
                    glIsFramebuffer(static_cast<GLuint>(framebuffer)) ? static_cast<GLuint>(framebuffer) : 0);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  gl::checkGlError("drawing the preview window");
}

void PreviewWindow::hold() {
  while (!window_.closeRequested() && pendingInterrupt() == 0) {
    draw();  // the window system may have lost what was shown (an expose)
    window_.processEvents(0.25);
  }
}

}  // namespace ibl::render
