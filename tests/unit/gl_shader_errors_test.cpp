// Shader sources from files with includes, and driver messages mapped back
// to the real file and line.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "gl/info_log.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

// The ToolError text of building a fragment shader, or "" when it compiles.
std::string compileError(const gl::ShaderSource& source) {
  try {
    gl::compileShader(GL_FRAGMENT_SHADER, source);
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

std::string linkError(const std::string& fragmentFile) {
  try {
    gl::loadProgram(gl::kFullscreenVertexShader, fragmentFile);
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(GlShaderErrors, ErrorInIncludedFileNamesThatFileAndLine) {
  test::glContext();
  const std::string what = compileError(gl::ShaderSource("test/error_in_include.frag"));
  EXPECT_TRUE(contains(what, "shaders/test/inc/error_helper.glsl:5: error")) << what;
  EXPECT_FALSE(contains(what, "error_in_include.frag:")) << what;
}

TEST(GlShaderErrors, LinesResumeAfterAnInclude) {
  test::glContext();
  const std::string what = compileError(gl::ShaderSource("test/error_after_include.frag"));
  EXPECT_TRUE(contains(what, "shaders/test/error_after_include.frag:9: error")) << what;
  // good_helper.glsl is included twice but pasted once, so no redefinition error.
  EXPECT_FALSE(contains(what, "good_helper.glsl")) << what;
}

TEST(GlShaderErrors, MissingIncludeIsReportedWithFileAndLine) {
  try {
    gl::ShaderSource("test/missing_include.frag");
    FAIL() << "missing include accepted";
  } catch (const ToolError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "shaders/test/missing_include.frag:3: cannot find include")) << what;
    EXPECT_TRUE(contains(what, "test/inc/does_not_exist.glsl")) << what;
  }
}

TEST(GlShaderErrors, IncludeCycleIsReported) {
  try {
    gl::ShaderSource("test/include_cycle.frag");
    FAIL() << "include cycle accepted";
  } catch (const ToolError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "cycle_b.glsl:3: include cycle")) << what;
  }
}

TEST(GlShaderErrors, MissingTopLevelFileIsReported) {
  EXPECT_THROW(gl::ShaderSource("test/no_such_shader.frag"), ToolError);
}

TEST(GlShaderErrors, TextChunkKeepsItsNameAndLineOffset) {
  test::glContext();
  gl::ShaderSource source("test/brdf_host.frag");
  // A stand-in for user BRDF code taken from line 20 of its .brdf file; line 22 is wrong.
  source.addText("my_material.brdf", 20,
                 "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
                 "  float d = dot(N, L);\n"
                 "  return vec3(d) * notDeclaredHere;\n"
                 "}\n");
  source.addText("<main>", 1,
                 "void main() { fragColour = vec4(BRDF(vec3(0,0,1), vec3(0,0,1), vec3(0,0,1), "
                 "vec3(1,0,0), vec3(0,1,0)), 1.0); }\n");
  const std::string what = compileError(source);
  EXPECT_TRUE(contains(what, "my_material.brdf:22: error")) << what;
}

TEST(GlShaderErrors, ValidSourceCompiles) {
  test::glContext();
  gl::ShaderSource source("test/brdf_host.frag");
  source.addText("<main>", 1, "void main() { fragColour = vec4(1.0); }\n");
  EXPECT_EQ(compileError(source), "");
}

TEST(GlShaderErrors, LinkErrorIsReported) {
  test::glContext();
  const std::string what = linkError("test/link_error.frag");
  EXPECT_TRUE(contains(what, "link error")) << what;
  EXPECT_TRUE(contains(what, "test/link_error.frag")) << what;
}

TEST(GlInfoLog, ParsesMesaNvidiaAndOtherFormats) {
  auto mesa = gl::parseLogLine("2:12(5): error: `x' undeclared");
  ASSERT_TRUE(mesa);
  EXPECT_EQ(mesa->sourceString, 2);
  EXPECT_EQ(mesa->line, 12);
  EXPECT_EQ(mesa->severity, "error");
  EXPECT_EQ(mesa->text, "`x' undeclared");
  auto pre = gl::parseLogLine("0:3(10): preprocessor error: syntax error");
  ASSERT_TRUE(pre);
  EXPECT_EQ(pre->severity, "preprocessor error");
  auto nv = gl::parseLogLine("1(12) : error C1008: undefined variable \"x\"");
  ASSERT_TRUE(nv);
  EXPECT_EQ(nv->sourceString, 1);
  EXPECT_EQ(nv->line, 12);
  EXPECT_EQ(nv->severity, "error C1008");
  EXPECT_EQ(nv->text, "undefined variable \"x\"");
  auto other = gl::parseLogLine("ERROR: 0:7: 'x' : undeclared identifier");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->line, 7);
  EXPECT_FALSE(gl::parseLogLine("some free text"));
}

TEST(GlInfoLog, MapsSourceStringsToNames) {
  const std::vector<std::string> names = {"a.frag", "lib/b.glsl"};
  // The file comes from the line (Mesa may say string 0 for any file).
  EXPECT_EQ(gl::mapInfoLog("1:1000004(2): error: bad\n0(9) : warning C7050: hmm\n\nfree text\n", names),
            "lib/b.glsl:4: error: bad\na.frag:9: warning C7050: hmm\nfree text");
  EXPECT_EQ(gl::mapInfoLog("0:1000007(3): error: wrong string number", names),
            "lib/b.glsl:7: error: wrong string number");
  EXPECT_EQ(gl::mapInfoLog("5:5000001(1): error: x", names), "<source 5>:1: error: x");
}

TEST(GlShaderSource, AssemblyPutsVersionFirstAndKeepsLines) {
  const gl::AssembledSource a = gl::assembleSource(
      {{"main.frag", 1, "// c\n#version 410 core\nfoo\n"}, {"inc.glsl", 1, "bar\n"}, {"main.frag", 4, "baz\n"}});
  EXPECT_EQ(a.text, "#version 410 core\n#line 1 0\n// c\n\nfoo\n#line 1000001 1\nbar\n#line 4 0\nbaz\n");
  EXPECT_EQ(a.stringNames, (std::vector<std::string>{"main.frag", "inc.glsl"}));
  EXPECT_THROW(gl::assembleSource({{"a", 1, "x\n"}, {"b", 1, "#version 410\n"}}), ToolError);
}
