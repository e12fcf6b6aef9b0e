#include "gl/context.hpp"

#include "gl/gl.hpp"

#include <cstdlib>
#include <functional>
#include <vector>

#include "core/error.hpp"
#include "gl/backend.hpp"

namespace ibl::gl {

namespace {

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// Loads the GL entry points and checks the context is what we asked for.
// Throws BackendError so the caller moves on to the next platform.
void loadAndCheckGl(ContextInfo& info) {
  glewExperimental = GL_TRUE;  // core profiles need it: GLEW would otherwise skip most functions
  const GLenum status = glewInit();
  // Debian's GLEW is built for GLX: on an EGL context it loads every GL function
  // and then fails on the missing GLX display, which we do not need.
  if (status != GLEW_OK && status != GLEW_ERROR_NO_GLX_DISPLAY)
    throw detail::BackendError(std::string("glewInit failed: ") +
                               reinterpret_cast<const char*>(glewGetErrorString(status)));
  while (glGetError() != GL_NO_ERROR) {
  }  // glewInit may leave GL_INVALID_ENUM behind on core profiles
  // glGetString and glGetIntegerv are libGL exports; a 2.0+ entry point shows whether loading worked.
  if (!glCreateProgram || !glGenVertexArrays) throw detail::BackendError("GL entry points did not load");
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  info.renderer = glString(GL_RENDERER);
  info.vendor = glString(GL_VENDOR);
  info.version = glString(GL_VERSION);
  info.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  if (info.major * 100 + info.minor < 401)
    throw detail::BackendError("got OpenGL " + std::to_string(info.major) + "." + std::to_string(info.minor) + " (" +
                               info.renderer + "), need 4.1 core");
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (!(profile & GL_CONTEXT_CORE_PROFILE_BIT)) throw detail::BackendError("context is not a core profile");
}

std::function<std::unique_ptr<detail::Backend>()> factoryFor(Platform p, const std::optional<WindowRequest>& window) {
  switch (p) {
    case Platform::Surfaceless:
      return detail::createSurfacelessBackend;
    case Platform::Device:
      return detail::createDeviceBackend;
    case Platform::Glfw:
      return [window] { return detail::createGlfwBackend(window ? &*window : nullptr); };
  }
  return nullptr;
}

}  // namespace

std::string platformName(Platform platform) {
  switch (platform) {
    case Platform::Surfaceless:
      return "surfaceless";
    case Platform::Device:
      return "device";
    case Platform::Glfw:
      return "glfw";
  }
  return "?";
}

std::optional<Platform> parsePlatform(const std::string& name) {
  for (Platform p : {Platform::Surfaceless, Platform::Device, Platform::Glfw})
    if (platformName(p) == name) return p;
  return std::nullopt;
}

Context::Context(const ContextOptions& options) {
  create(options, std::nullopt);
}

Context::Context(const WindowRequest& window) {
  create({}, window);
}

void Context::create(const ContextOptions& options, const std::optional<WindowRequest>& window) {
  std::vector<Platform> order;
  std::string skipped;
  if (window) {
    order = {Platform::Glfw};
  } else if (options.platform) {
    order = {*options.platform};
  } else if (const char* env = std::getenv("BRDFIBL_GL_PLATFORM"); env && *env) {
    const auto forced = parsePlatform(env);
    if (!forced)
      throw ToolError("", "BRDFIBL_GL_PLATFORM=" + std::string(env) + " is not one of surfaceless, device, glfw",
                      kExitUsage);
    order = {*forced};
  } else {
    order = {Platform::Surfaceless, Platform::Device};
    // A GLFW attempt without an X display only adds noise (and, on some
    // builds, a Wayland connection attempt), so it needs DISPLAY.
    if (const char* display = std::getenv("DISPLAY"); display && *display)
      order.push_back(Platform::Glfw);
    else
      skipped = "; glfw: skipped (DISPLAY not set)";
  }

  std::string reasons;
  for (Platform p : order) {
    try {
      auto backend = factoryFor(p, window)();
      ContextInfo info;
      info.platform = p;
      loadAndCheckGl(info);
      info.details = backend->details();
      // Cube lookups near face edges must not depend on the driver's default.
      glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
      backend_ = std::move(backend);
      info_ = std::move(info);
      return;
    } catch (const detail::BackendError& e) {
      reasons += (reasons.empty() ? "" : "; ") + platformName(p) + ": " + e.what();
    }
  }
  throw ToolError("", "no OpenGL 4.1 core context: " + reasons + skipped);
}

Context::~Context() = default;

void Context::makeCurrent() {
  backend_->makeCurrent();
}

Window* Context::window() {
  return backend_->window();
}

}  // namespace ibl::gl
