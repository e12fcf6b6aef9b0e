// BRDFs compiled on the GL driver: GLSL errors at the .brdf line, parameter
// overrides reaching the shader, upstream-style files compiling unchanged,
// and --check catching samplers that are wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "brdf/check.hpp"
#include "brdf/compiled_brdf.hpp"
#include "brdf/param_table.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"

using namespace ibl;
using namespace ibl::brdf;
namespace fs = std::filesystem;

namespace {

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("brdf_gl_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string compileError(const fs::path& p) {
  try {
    compileAllModes(compileBrdfFile(p.string(), {}));
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(BrdfCompileGl, GlslErrorIsReportedAtTheBrdfLine) {
  test::glContext();
  const fs::path p = writeTemp("bad.brdf",
                               "analytic\n::begin parameters\nfloat k 0 1 0.5\n::end parameters\n\n::begin shader\n"
                               "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n"
                               "    float a = k * undefinedThing;\n    return vec3(a);\n}\n::end shader\n");
  const std::string what = compileError(p);
  fs::remove(p);
  EXPECT_NE(what.find(p.string() + ":9: error"), std::string::npos) << what;
}

TEST(BrdfCompileGl, UpstreamStyleFilesCompileUnchanged) {
  test::glContext();
  // Helpers named like upstream's (PI, sqr, SchlickFresnel) at global scope, a
  // divide_by_NdotL switch, #defines, bool and colour parameters, comments.
  const std::string text = R"(analytic

# Disney-style helper names; these must not collide with anything of ours
::begin parameters
float roughness 0.01 1 0.5
color baseColor .82 .67 .16
bool divide_by_NdotL 1
::end parameters

::begin shader
#define USE_SCHLICK 1
const float PI = 3.14159265358979323846;
float sqr(float x) { return x*x; }
float SchlickFresnel(float u) { float m = clamp(1-u, 0, 1); return pow(m, 5); }
vec3 mon2lin(vec3 x) { return vec3(pow(x[0], 2.2), pow(x[1], 2.2), pow(x[2], 2.2)); }
vec3 BRDF( vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y )
{
    float NdotL = dot(N,L);
    vec3 H = normalize(L+V);
#if USE_SCHLICK
    float F = SchlickFresnel(dot(L,H));
#else
    float F = 1.0;
#endif
    vec3 v = mon2lin(baseColor) * (1.0 - F) / PI * sqr(roughness);
    if (divide_by_NdotL) v /= max(NdotL, 1e-4);
    return v;
}
::end shader
)";
  const fs::path p = writeTemp("upstream.brdf", text);
  EXPECT_EQ(compileError(p), "");
  // Without its own PI, the file gets ours.
  std::string noPi = text;
  noPi.erase(noPi.find("const float PI"), std::string("const float PI = 3.14159265358979323846;\n").size());
  const fs::path q = writeTemp("nopi.brdf", noPi);
  EXPECT_EQ(compileError(q), "");
  EXPECT_EQ(compileBrdfFile(q.string(), {}).provided.piLine, 0);
  fs::remove(p), fs::remove(q);
}

// Files in upstream's exact format (tests/data/upstream): they compile unchanged.
TEST(BrdfCompileGl, UpstreamFormatFilesCompile) {
  test::glContext();
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BRDFIBL_SOURCE_DIR) / "tests/data/upstream")) {
    if (e.path().extension() != ".brdf") continue;
    EXPECT_EQ(compileError(e.path()), "") << e.path();
    const CompiledBrdf b = compileBrdfFile(e.path().string(), {});
    EXPECT_EQ(b.provided.sampleLine, 0) << "upstream files use the default sampler";
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(BrdfCompileGl, EveryLibraryFileCompiles) {
  test::glContext();
  int n = 0;
  for (const auto& e : fs::directory_iterator(dataPath("brdfs"))) {
    if (e.path().extension() != ".brdf") continue;
    const CompiledBrdf b = compileBrdfFile(e.path().string(), {});
    EXPECT_NO_THROW(compileAllModes(b)) << e.path();
    EXPECT_GT(b.provided.sampleLine, 0) << e.path() << " has no sampleBRDF";
    EXPECT_GT(b.provided.pdfLine, 0) << e.path() << " has no pdfBRDF";
    const std::string text = readFile(e.path());
    EXPECT_NE(text.find("# "), std::string::npos);
    ++n;
  }
  EXPECT_GE(n, 2);
}

TEST(BrdfCompileGl, ParameterOverridesReachTheShader) {
  test::glContext();
  const fs::path p = writeTemp("lambert.brdf", readFile(dataPath("brdfs/lambert.brdf")));
  const CompiledBrdf b = compileBrdfFile(p.string(), {"scale=0.5", "albedo=0.25,0.5,1"});
  fs::remove(p);
  // Directional albedo measured by --check's sampler: scale * albedo.
  CheckOptions o;
  o.viewAngles = {30.0};
  const CheckReport r = runCheck(b, o);
  ASSERT_FALSE(r.cases.empty());
  EXPECT_NEAR(r.cases[0].albedo, 0.5, 1e-3);  // the largest channel: 0.5 * 1
  EXPECT_TRUE(r.passed());
}

TEST(BrdfCompileGl, CheckFailsAScaledPdfAndAMismatchedSamplerPdf) {
  test::glContext();
  const std::string lambert = readFile(dataPath("brdfs/lambert.brdf"));
  auto replaced = [&](std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  CheckOptions o;
  o.viewAngles = {0.0, 60.0};
  auto check = [&](const std::string& name, const std::string& text) {
    const fs::path p = writeTemp(name, text);
    const CheckReport r = runCheck(compileBrdfFile(p.string(), {}), o);
    fs::remove(p);
    return r;
  };
  // Both the sampler's pdf and pdfBRDF scaled by 0.7: consistent with each other, wrong density.
  std::string scaled = replaced(lambert, "pdf = z / PI;", "pdf = 0.7 * z / PI;");
  scaled = replaced(scaled, "return max(dot(L, N), 0.0) / PI;", "return 0.7 * max(dot(L, N), 0.0) / PI;");
  const CheckReport a = check("scaled.brdf", scaled);
  EXPECT_FALSE(a.passed());
  EXPECT_TRUE(a.cases[0].failChiSquare);
  EXPECT_FALSE(a.cases[0].failMismatch);
  // Scaled by 1.3: the integral over 1 fails too.
  std::string over = replaced(lambert, "pdf = z / PI;", "pdf = 1.3 * z / PI;");
  over = replaced(over, "return max(dot(L, N), 0.0) / PI;", "return 1.3 * max(dot(L, N), 0.0) / PI;");
  const CheckReport b = check("over.brdf", over);
  EXPECT_TRUE(b.cases[0].failIntegral);
  EXPECT_TRUE(b.cases[0].failChiSquare);
  // Only the sampler's returned pdf off: test 3 fails, the chi-square of the directions does not.
  const CheckReport c = check("mismatch.brdf", replaced(lambert, "pdf = z / PI;", "pdf = 1.05 * z / PI;"));
  EXPECT_TRUE(c.cases[0].failMismatch);
  EXPECT_FALSE(c.cases[0].failChiSquare);
  // A sampler that returns NaN somewhere fails test 1.
  const CheckReport d =
      check("nan.brdf", replaced(lambert, "pdf = z / PI;", "pdf = u.x < 0.01 ? sqrt(-1.0 - u.x) : z / PI;"));
  EXPECT_TRUE(d.cases[0].failValues);
  // And the real file passes.
  EXPECT_TRUE(check("ok.brdf", lambert).passed());
}

TEST(BrdfCompileGl, DefaultSamplerPassesCheckAndSamplerWithoutPdfIsRefusedForMis) {
  test::glContext();
  // No sampleBRDF or pdfBRDF: shaders/brdf/default_sampling.glsl must be a correct cosine sampler.
  const fs::path p = writeTemp("plain.brdf",
                               "analytic\n::begin parameters\nfloat k 0 1 0.5\n::end parameters\n::begin shader\n"
                               "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
                               "  return dot(L, N) > 0.0 && dot(V, N) > 0.0 ? vec3(k / PI) : vec3(0.0); }\n"
                               "::end shader\n");
  const CompiledBrdf plain = compileBrdfFile(p.string(), {});
  EXPECT_EQ(plain.provided.sampleLine, 0);
  EXPECT_EQ(modeRefusal("mis", plain.provided, plain.displayName), "");
  CheckOptions o;
  o.viewAngles = {0.0, 70.0};
  const CheckReport r = runCheck(plain, o);
  EXPECT_TRUE(r.passed());
  EXPECT_NEAR(r.cases[0].albedo, 0.5, 2e-3);
  // A sampler without its pdf compiles, but mis and --check refuse it, naming the line.
  std::ofstream(p)
      << "analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(0.1); }\n"
         "vec3 sampleBRDF(vec2 u, vec3 V, vec3 N, vec3 X, vec3 Y, out float pdf) { pdf = 1.0; return N; }\n"
         "::end shader\n";
  const CompiledBrdf noPdf = compileBrdfFile(p.string(), {});
  EXPECT_NO_THROW(compileAllModes(noPdf));
  const std::string refusal = modeRefusal("mis", noPdf.provided, noPdf.displayName);
  EXPECT_EQ(refusal.rfind(p.string() + ":4: sampleBRDF has no pdfBRDF: the mis mode needs", 0), 0u) << refusal;
  EXPECT_EQ(modeRefusal("brdf-is", noPdf.provided, noPdf.displayName), "");
  EXPECT_THROW(runCheck(noPdf, o), ToolError);
  fs::remove(p);
}

// GGX at alpha 1e-4 seen at 89.9 degrees: the reflected lobe is 3.5e-7 rad across,
// a few float32 steps of L. --check must still see a pdf that is wrong there:
// alpha 10% off in pdfBRDF only (the sampler right), the VNDF pdf without the
// reflection's Jacobian 1 / (4 V.H), and a pdf 1.3 times too large (its integral).
// The right pdf passes (before the pdf integral followed the lobe in phi strips
// and the chi-square allowed for float32 rounding at bin edges: p = 0).
TEST(BrdfCompileGl, CheckFailsWrongGgxPdfsAtAlpha1e4AndGrazing) {
  test::glContext();
  std::string ggx = readFile(dataPath("brdfs/ggx.brdf"));
  auto replaced = [](std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  // One parameter set: alpha 1e-4, no anisotropy.
  ggx = replaced(ggx, "float alpha 0.0001 1 0.3", "float alpha 0.0001 0.0001 0.0001");
  ggx = replaced(ggx, "float anisotropy 0 0.9 0", "float anisotropy 0 0 0");
  ggx = replaced(ggx, "float f0 0 1 0.04", "float f0 0.04 0.04 0.04");
  const std::string pdf = "    return ggxD(h) / ((1.0 + ggxLambda(v)) * 4.0 * v.z);";
  CheckOptions o;
  o.viewAngles = {89.9};
  auto check = [&](const std::string& name, const std::string& text) {
    const fs::path p = writeTemp(name, text);
    const CheckReport r = runCheck(compileBrdfFile(p.string(), {}), o);
    fs::remove(p);
    EXPECT_EQ(r.cases.size(), 1u);
    return r.cases.at(0);
  };
  const CaseResult right = check("ggx_1e4.brdf", ggx);
  EXPECT_FALSE(right.failed()) << right.pValue << " " << right.pdfIntegral;
  const CaseResult alpha =
      check("ggx_alpha.brdf",
            replaced(ggx, pdf, "    return ggxD(vec3(h.xy / 1.1, h.z)) / (1.21 * (1.0 + ggxLambda(v)) * 4.0 * v.z);"));
  EXPECT_TRUE(alpha.failChiSquare) << alpha.pValue;
  EXPECT_FALSE(alpha.failMismatch);
  const CaseResult jacobian =
      check("ggx_jacobian.brdf", replaced(ggx, pdf, "    return ggxD(h) * dot(v, h) / ((1.0 + ggxLambda(v)) * v.z);"));
  EXPECT_TRUE(jacobian.failChiSquare) << jacobian.pValue;
  const CaseResult scaled =
      check("ggx_scaled.brdf", replaced(ggx, pdf, "    return 1.3 * ggxD(h) / ((1.0 + ggxLambda(v)) * 4.0 * v.z);"));
  EXPECT_TRUE(scaled.failIntegral) << scaled.pdfIntegral;
  EXPECT_TRUE(scaled.failChiSquare);
}
