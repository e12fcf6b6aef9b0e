#pragma once
// brdf-render --preview: the accumulation after each pass in a GLFW window.
// The render runs in the window's own context (FBOs as always); showing an
// image uploads it, already tone-mapped on the CPU by the PNG's function
// (render_output's toneMapped), and draws it into the default framebuffer,
// so the window shows exactly what the PNG would hold at that pass.
#include <string>

#include "gl/context.hpp"
#include "gl/fullscreen.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "image/image.hpp"

namespace ibl::render {

// The window's size for an image: the image's, scaled down to fit 1024 x 1024.
void previewWindowSize(int imageWidth, int imageHeight, int& width, int& height);

class PreviewWindow {
 public:
  // window: the visible window of the current context (Context(WindowRequest)).
  explicit PreviewWindow(gl::Window& window);

  // Shows an RGBA image of values in [0, 1] (toneMapped), row 0 at the top.
  // Leaves the caller's framebuffer, viewport, program and texture bindings as they were.
  void show(const Image& toneMapped);
  // Redraws the last image until the user closes the window or SIGINT/SIGTERM arrives.
  void hold();

 private:
  void draw();

  gl::Window& window_;
  gl::ShaderProgram program_;
  gl::Texture texture_;
  gl::FullscreenTriangle triangle_;
  bool hasImage_ = false;
};

// What --preview needs before any work: a display. ToolError (one line) without one.
void requirePreviewDisplay();
// The context of the preview window (the image's size, previewWindowSize), or a
// ToolError naming --preview and DISPLAY when the window system refuses one.
gl::Context openPreviewContext(int imageWidth, int imageHeight, const std::string& title);

}  // namespace ibl::render
