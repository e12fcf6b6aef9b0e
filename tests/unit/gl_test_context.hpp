#pragma once
// One GL context per test process: ctest runs each test in its own process,
// and a plain ./unit_tests run shares this one (EGL allows one per display).
#include "gl/context.hpp"

namespace ibl::test {

inline const gl::Context& glContext() {
  static const gl::Context context;
  return context;
}

}  // namespace ibl::test
