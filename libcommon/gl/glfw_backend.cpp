// GLFW backend: a hidden window's context, for machines with an X display but
// no usable headless EGL (some older proprietary drivers).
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

class GlfwBackend final : public Backend {
 public:
  GlfwBackend() {
    lastGlfwError.clear();
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) failGlfw("glfwInit");
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(16, 16, "brdf-ibl", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      failGlfw("glfwCreateWindow(hidden, 4.1 core)");
    }
    makeCurrent();
  }
  ~GlfwBackend() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  void makeCurrent() override { glfwMakeContextCurrent(window_); }
  std::string details() const override { return std::string("GLFW ") + glfwGetVersionString(); }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> createGlfwBackend() {
  return std::make_unique<GlfwBackend>();
}

}  // namespace ibl::gl::detail
