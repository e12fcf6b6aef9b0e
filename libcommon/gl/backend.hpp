#pragma once
// Internal to libcommon/gl: one way of getting a current GL context. A factory
// throws BackendError with a short reason when its platform is unusable, so
// Context can try the next one and name every reason in its final error.
#include <memory>
#include <stdexcept>
#include <string>

#include "gl/context.hpp"

namespace ibl::gl::detail {

class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual void makeCurrent() = 0;
  // Platform facts for metadata (EGL vendor and version, device extensions...).
  virtual std::string details() const = 0;
  // The visible window, for a backend made with a WindowRequest.
  virtual Window* window() { return nullptr; }
};

std::unique_ptr<Backend> createSurfacelessBackend();
std::unique_ptr<Backend> createDeviceBackend();
// window: null for the usual hidden 16x16 window.
std::unique_ptr<Backend> createGlfwBackend(const WindowRequest* window);

}  // namespace ibl::gl::detail
