// EGL backends: surfaceless (Mesa) and device (EGL_EXT_platform_device, the
// NVIDIA way). Neither needs a window system; the context has no surface at all
// and renders only into framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "gl/backend.hpp"

namespace ibl::gl::detail {

namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return "EGL error 0x" + [&] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(code));
        return std::string(buf);
      }();
  }
}

[[noreturn]] void failEgl(const std::string& what) {
  throw BackendError(what + " failed (" + eglErrorName(eglGetError()) + ")");
}

// Whole-word search in a space-separated extension string.
bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

const char* clientExtensions() {
  // Querying EGL_NO_DISPLAY gives the client extensions (EGL_EXT_client_extensions).
  return eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
}

PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplayExt() {
  auto fn = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!fn) throw BackendError("eglGetPlatformDisplayEXT is not available");
  return fn;
}

class EglBackend final : public Backend {
 public:
  // Takes an uninitialised display; terminates it if anything below fails.
  EglBackend(EGLDisplay display, std::string extraDetails) : display_(display), extra_(std::move(extraDetails)) {
    if (display_ == EGL_NO_DISPLAY) failEgl("eglGetPlatformDisplay");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) failEgl("eglInitialize");
    try {
      if (!eglBindAPI(EGL_OPENGL_API)) failEgl("eglBindAPI(EGL_OPENGL_API)");
      const EGLConfig config = chooseConfig();
      const EGLint contextAttribs[] = {
          EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 1, EGL_CONTEXT_OPENGL_PROFILE_MASK,
          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
      if (context_ == EGL_NO_CONTEXT) failEgl("eglCreateContext(4.1 core)");
      makeCurrent();
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglBackend() override { release(); }

  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) failEgl("eglMakeCurrent(no surface)");
  }

  std::string details() const override {
    auto str = [&](EGLint name) {
      const char* s = eglQueryString(display_, name);
      return std::string(s ? s : "?");
    };
    return "EGL " + str(EGL_VERSION) + ", vendor " + str(EGL_VENDOR) + (extra_.empty() ? "" : ", " + extra_);
  }

 private:
  EGLConfig chooseConfig() {
    // Surface type 0 asks for no surface support at all; some drivers only list
    // configs that support pbuffers, hence the fallback.
    for (EGLint surfaceType : {EGLint{0}, EGLint{EGL_PBUFFER_BIT}}) {
      const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, surfaceType, EGL_NONE};
      EGLConfig config = nullptr;
      EGLint count = 0;
      if (eglChooseConfig(display_, attribs, &config, 1, &count) && count > 0) return config;
    }
    failEgl("eglChooseConfig(EGL_OPENGL_BIT)");
  }

  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
    eglReleaseThread();
    display_ = EGL_NO_DISPLAY;
    context_ = EGL_NO_CONTEXT;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string extra_;
};

}  // namespace

std::unique_ptr<Backend> createSurfacelessBackend() {
  if (!hasExtension(clientExtensions(), "EGL_MESA_platform_surfaceless"))
    throw BackendError("EGL_MESA_platform_surfaceless not offered");
  const EGLDisplay display = getPlatformDisplayExt()(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  return std::make_unique<EglBackend>(display, "");
}

std::unique_ptr<Backend> createDeviceBackend() {
  const char* client = clientExtensions();
  if (!hasExtension(client, "EGL_EXT_platform_device")) throw BackendError("EGL_EXT_platform_device not offered");
  if (!hasExtension(client, "EGL_EXT_device_enumeration") && !hasExtension(client, "EGL_EXT_device_base"))
    throw BackendError("EGL_EXT_device_enumeration not offered");
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!queryDevices) throw BackendError("eglQueryDevicesEXT is not available");
  const auto getDisplay = getPlatformDisplayExt();

  std::vector<EGLDeviceEXT> devices(16);
  EGLint count = 0;
  if (!queryDevices(static_cast<EGLint>(devices.size()), devices.data(), &count)) failEgl("eglQueryDevicesEXT");
  if (count <= 0) throw BackendError("no EGL devices");

  // The first device that gives a 4.1 core context wins; the reasons of the others are kept.
  std::string reasons;
  for (EGLint d = 0; d < count; ++d) {
    std::string name = "device " + std::to_string(d);
    if (queryDeviceString) {
      const char* ext = queryDeviceString(devices[d], EGL_EXTENSIONS);
      if (hasExtension(ext, "EGL_EXT_device_drm")) {
        if (const char* file = queryDeviceString(devices[d], EGL_DRM_DEVICE_FILE_EXT))
          name += " (" + std::string(file) + ")";
      } else if (hasExtension(ext, "EGL_MESA_device_software")) {
        name += " (software)";
      }
    }
    try {
      return std::make_unique<EglBackend>(getDisplay(EGL_PLATFORM_DEVICE_EXT, devices[d], nullptr),
                                          name + " of " + std::to_string(count));
    } catch (const BackendError& e) {
      reasons += (reasons.empty() ? "" : ", ") + name + ": " + e.what();
    }
  }
  throw BackendError(reasons);
}

}  // namespace ibl::gl::detail
