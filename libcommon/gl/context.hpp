#pragma once
// A headless OpenGL 4.1 core context, current on the creating thread.
// Tried in order: EGL surfaceless (Mesa), EGL device (NVIDIA), then GLFW with a
// hidden window when DISPLAY is set. BRDFIBL_GL_PLATFORM=surfaceless|device|glfw
// forces one. GL function pointers are loaded through GLEW.
//
// Only one Context may live in a process at a time: EGL hands out one display
// per platform, and destroying a context terminates it.
#include <memory>
#include <optional>
#include <string>

namespace ibl::gl {

enum class Platform { Surfaceless, Device, Glfw };

// "surfaceless", "device", "glfw".
std::string platformName(Platform platform);
// The inverse; std::nullopt for an unknown name.
std::optional<Platform> parsePlatform(const std::string& name);

struct ContextInfo {
  Platform platform{};
  std::string renderer;     // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string vendor;       // GL_VENDOR
  std::string version;      // GL_VERSION
  std::string glslVersion;  // GL_SHADING_LANGUAGE_VERSION
  std::string details;      // platform specifics (EGL vendor/version, device), for metadata
  int major = 0, minor = 0;
};

// A visible window whose context does the rendering (brdf-render --preview):
// only the GLFW platform offers one, so asking for it skips the others.
struct WindowRequest {
  int width = 0, height = 0;  // client area, screen pixels
  std::string title;
};

// The window of a context made with a WindowRequest: its default framebuffer
// is what the screen shows; the rendering itself stays in FBOs.
class Window {
 public:
  virtual ~Window() = default;
  virtual void framebufferSize(int& width, int& height) const = 0;
  virtual void swapBuffers() = 0;
  // Handles pending window-system events, waiting at most timeoutSeconds for one (0: none).
  virtual void processEvents(double timeoutSeconds) = 0;
  virtual bool closeRequested() const = 0;
};

struct ContextOptions {
  // Force one platform; when empty, $BRDFIBL_GL_PLATFORM or else the default order.
  std::optional<Platform> platform;
};

namespace detail {
class Backend;
}

class Context {
 public:
  // Throws ToolError naming every platform tried and why it failed.
  explicit Context(const ContextOptions& options = {});
  // A visible GLFW window's context (needs a display); $BRDFIBL_GL_PLATFORM is ignored.
  explicit Context(const WindowRequest& window);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ContextInfo& info() const { return info_; }
  // Makes the context current again on this thread (after another library changed it).
  void makeCurrent();
  // The visible window of Context(WindowRequest); null otherwise.
  Window* window();

 private:
  void create(const ContextOptions& options, const std::optional<WindowRequest>& window);

  std::unique_ptr<detail::Backend> backend_;
  ContextInfo info_;
};

}  // namespace ibl::gl
