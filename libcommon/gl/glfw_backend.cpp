// GLFW backend: a hidden window's context, for machines with an X display but
// no usable headless EGL (some older proprietary drivers); or, when asked
// (brdf-render --preview), a visible window whose context renders and shows.
// No GL header from GLFW: this file calls no GL function.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "gl/backend.hpp"

namespace ibl::gl::detail {

namespace {

// GLFW reports errors through a callback; keep the last one for the reason text.
thread_local std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
  lastGlfwError = std::string(description ? description : "unknown") + " (" + std::to_string(code) + ")";
}

[[noreturn]] void failGlfw(const std::string& what) {
  throw BackendError(what + " failed" + (lastGlfwError.empty() ? "" : ": " + lastGlfwError));
}

class GlfwBackend final : public Backend, public Window {
 public:
  explicit GlfwBackend(const WindowRequest* request) : visible_(request != nullptr) {
    lastGlfwError.clear();
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) failGlfw("glfwInit");
    glfwWindowHint(GLFW_VISIBLE, visible_ ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const int w = visible_ ? request->width : 16, h = visible_ ? request->height : 16;
    window_ = glfwCreateWindow(w, h, visible_ ? request->title.c_str() : "brdf-ibl", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      failGlfw(visible_ ? "glfwCreateWindow(" + std::to_string(w) + "x" + std::to_string(h) + ", 4.1 core)"
                        : "glfwCreateWindow(hidden, 4.1 core)");
    }
    makeCurrent();
    if (visible_) glfwSwapInterval(0);  // the render must not wait for the screen's refresh
  }
  ~GlfwBackend() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  void makeCurrent() override { glfwMakeContextCurrent(window_); }
  std::string details() const override { return std::string("GLFW ") + glfwGetVersionString(); }
  Window* window() override { return visible_ ? this : nullptr; }

  void framebufferSize(int& width, int& height) const override { glfwGetFramebufferSize(window_, &width, &height); }
  void swapBuffers() override { glfwSwapBuffers(window_); }
  void processEvents(double timeoutSeconds) override {
    if (timeoutSeconds > 0)
      glfwWaitEventsTimeout(timeoutSeconds);
    else
      glfwPollEvents();
  }
  bool closeRequested() const override { return glfwWindowShouldClose(window_) != 0; }

 private:
  bool visible_;
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> createGlfwBackend(const WindowRequest* window) {
  return std::make_unique<GlfwBackend>(window);
}

}  // namespace ibl::gl::detail
