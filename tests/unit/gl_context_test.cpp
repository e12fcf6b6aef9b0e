// The headless context: version, strings, platform names and failure text.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.hpp"
#include "gl/gl.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

TEST(GlContext, IsAtLeast41CoreWithStrings) {
  const gl::ContextInfo& info = test::glContext().info();
  EXPECT_GE(info.major * 100 + info.minor, 401);
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_FALSE(info.vendor.empty());
  EXPECT_FALSE(info.version.empty());
  EXPECT_FALSE(info.details.empty());
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS));
  RecordProperty("platform", gl::platformName(info.platform));
  RecordProperty("renderer", info.renderer);
}

TEST(GlContext, PlatformNamesRoundTrip) {
  for (gl::Platform p : {gl::Platform::Surfaceless, gl::Platform::Device, gl::Platform::Glfw})
    EXPECT_EQ(gl::parsePlatform(gl::platformName(p)), p);
  EXPECT_FALSE(gl::parsePlatform("x11").has_value());
}

TEST(GlContext, FailureNamesThePlatformAndWhy) {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) GTEST_SKIP() << "DISPLAY is set: GLFW might succeed";
  try {
    gl::Context context(gl::ContextOptions{gl::Platform::Glfw});
    FAIL() << "GLFW made a context without DISPLAY";
  } catch (const ToolError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no OpenGL 4.1 core context"), std::string::npos) << what;
    EXPECT_NE(what.find("glfw: "), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}
