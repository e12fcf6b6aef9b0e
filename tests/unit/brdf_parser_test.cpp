// The .brdf parser: upstream's format loads, and every bad input gives one
// `file:line: what` line naming the right line.
#include <gtest/gtest.h>

#include <random>

#include "brdf/assembly.hpp"
#include "brdf/brdf_file.hpp"
#include "brdf/glsl_scan.hpp"
#include "core/error.hpp"

using namespace ibl;
using namespace ibl::brdf;

namespace {

const char* kUpstream = R"(analytic

# Blinn Phong based on halfway-vector, as BRDF Explorer ships it
# [type] [name] [min val] [max val] [default val]

::begin parameters
float n 1 1000 100
bool divide_by_NdotL 1
color Kd 0.5 0.25 1
::end parameters

::begin shader
#define SHININESS n
const float PI = 3.14159265358979323846;
float sqr(float x) { return x * x; }
vec3 BRDF( vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y )
{
    vec3 H = normalize(L+V);
    float val = pow(max(0,dot(N,H)),SHININESS);
    if (divide_by_NdotL)
        val = val / dot(N,L);
    return vec3(val) + Kd / PI;
}
::end shader

::begin isFunc
// upstream's importance-sampling hook: kept, not compiled
::end isFunc
)";

// The error text for text, or "" when it parses.
std::string errorOf(const std::string& text) {
  try {
    analyse(parseBrdfText("t.brdf", text));
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

std::string withParams(const std::string& params) {
  return "analytic\n::begin parameters\n" + params +
         "\n::end parameters\n::begin shader\n"
         "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1.0); }\n::end shader\n";
}

}  // namespace

TEST(BrdfParser, LoadsUpstreamFormat) {
  const BrdfFile f = parseBrdfText("blinn.brdf", kUpstream);
  ASSERT_EQ(f.parameters.size(), 3u);
  EXPECT_EQ(f.parameters[0].name, "n");
  EXPECT_EQ(f.parameters[0].line, 7);
  EXPECT_FLOAT_EQ(f.parameters[0].max, 1000);
  EXPECT_FLOAT_EQ(f.parameters[0].defaults[0], 100);
  EXPECT_EQ(f.parameters[1].type, ParamType::Bool);
  EXPECT_FLOAT_EQ(f.parameters[1].defaults[0], 1);
  EXPECT_EQ(f.parameters[2].type, ParamType::Color);
  EXPECT_FLOAT_EQ(f.parameters[2].defaults[1], 0.25f);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].firstLine, 13);
  EXPECT_EQ(f.blocks[0].text.substr(0, 17), "#define SHININESS");  // preprocessor lines kept
  EXPECT_EQ(f.compiledBlocks().size(), 1u);                        // isFunc is not compiled
  const Provided p = analyse(f);
  EXPECT_EQ(p.brdfLine, 16);
  EXPECT_EQ(p.piLine, 14);
  EXPECT_EQ(p.sampleLine, 0);
  EXPECT_TRUE(p.hasPdf());
}

TEST(BrdfParser, BadInputNamesTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "t.brdf:1: empty file"},
      {"measured\n", "t.brdf:1: the first line must be 'analytic'"},
      {withParams("vector v 1 2 3"), "t.brdf:3: unknown parameter type 'vector'"},
      {withParams("float a 0 1x 0.5"), "t.brdf:3: malformed number '1x'"},
      {withParams("float a 0 nan 0.5"), "t.brdf:3: malformed number 'nan'"},
      {withParams("float a 2 1 1.5"), "t.brdf:3: parameter 'a': min 2 is greater than max 1"},
      {withParams("float a 0 1 2"), "t.brdf:3: parameter 'a': default 2 is outside [0, 1]"},
      {withParams("float a 0 1 0.5\nbool a 1"), "t.brdf:4: duplicate parameter 'a' (first defined at line 3)"},
      {withParams("float 2a 0 1 0.5"), "t.brdf:3: parameter name '2a' is not a GLSL identifier"},
      {withParams("float ibl_x 0 1 0.5"), "t.brdf:3: parameter name 'ibl_x' is reserved"},
      {withParams("bool b 2"), "t.brdf:3: parameter 'b': a bool is 0 or 1"},
      {withParams("float a 0 1"), "t.brdf:3: expected 'float NAME MIN MAX DEFAULT'"},
      {withParams("color c 1 1"), "t.brdf:3: expected 'color NAME R G B'"},
      {"analytic\n::begin parameters\n::begin shader\n", "t.brdf:3: '::begin shader' inside the parameters block"},
      {"analytic\n::begin shader\nvoid f(){}\n", "t.brdf:2: ::begin shader is never closed"},
      {"analytic\n::begin shader\n::end parameters\n", "t.brdf:3: '::end parameters' does not close the shader"},
      {"analytic\n::end shader\n", "t.brdf:2: '::end shader' without a matching ::begin"},
      {"analytic\nfloat a 0 1 0\n", "t.brdf:2: unexpected text outside a block"},
      {"analytic\n::begin foo\n::end foo\n", "t.brdf:2: unknown block 'foo'"},
      {"analytic\n::begin shader\n::end shader\n::begin shader\n::end shader\n",
       "t.brdf:4: second ::begin shader block (the first is at line 2)"},
      {"analytic\n# no shader\n", "t.brdf:1: no ::begin shader block"},
      {"analytic\n::begin shader\nvec3 brdf(vec3 L) { return L; }\n// vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 "
       "Y) {}\n::end shader\n",
       "t.brdf:2: no BRDF function"},
      {"analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y);\n::end shader\n",
       "t.brdf:2: no BRDF function"},
      {"analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return L; }\n"
       "float pdfBRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return 1.0; }\n::end shader\n",
       "t.brdf:4: pdfBRDF without sampleBRDF"},
      {std::string("analytic\n\0", 10), "t.brdf:2: NUL byte"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string what = errorOf(text);
    EXPECT_EQ(what.substr(0, expected.size()), expected) << "input:\n" << text;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(BrdfParser, ScansGlobalPiButNotLocals) {
  auto piLine = [](const std::string& code) {
    return analyse(parseBrdfText("t.brdf", "analytic\n::begin shader\n" + code +
                                               "\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { float PI = 3.0; "
                                               "return vec3(PI); }\n::end shader\n"))
        .piLine;
  };
  EXPECT_EQ(piLine("const float PI = 3.14159;"), 3);
  EXPECT_EQ(piLine("#define PI 3.14159"), 3);
  EXPECT_EQ(piLine("float TWO = 2.0, PI = 3.14;"), 3);
  EXPECT_EQ(piLine("/* const float PI = 3.0; */\n// #define PI 3"), 0);  // comments do not count
  EXPECT_EQ(piLine("float halfPI() { return 1.57; }"), 0);               // the local PI in BRDF does not count
}

// A body's name is the identifier before the '(' its ')' closes, nested or after stray
// parentheses (found in one pass since a backward search per body was quadratic).
TEST(BrdfParser, FindsFunctionsByMatchingParentheses) {
  auto functions = [](const std::string& code) {
    const BrdfFile f = parseBrdfText("t.brdf", "analytic\n::begin shader\n" + code + "\n::end shader\n");
    std::string names;
    for (const auto& [name, line] : scanGlobals(f).functions) names += name + "@" + std::to_string(line) + " ";
    return names;
  };
  EXPECT_EQ(functions("vec3 g(vec3 a, float b[(2)]) { return a; }"), "g@3 ");
  EXPECT_EQ(functions("void a() {}\nvoid b() ) {}\nvoid c(int x) {}"), "a@3 c@5 ");  // b's ')' closes nothing
  EXPECT_EQ(functions("void f( ( ) {}"), "");  // the ')' closes the inner '(', which follows no name
  EXPECT_EQ(functions(") )\nvec3 h() {}"), "h@4 ");
}

TEST(BrdfParser, OverridesCheckNameTypeAndRange) {
  BrdfFile f = parseBrdfText("blinn.brdf", kUpstream);
  applyOverride(f, "n=250");
  applyOverride(f, "divide_by_NdotL=false");
  applyOverride(f, "Kd=0.1,0.2,0.3");
  EXPECT_FLOAT_EQ(f.parameters[0].value[0], 250);
  EXPECT_FLOAT_EQ(f.parameters[0].defaults[0], 100);
  EXPECT_FLOAT_EQ(f.parameters[1].value[0], 0);
  EXPECT_FLOAT_EQ(f.parameters[2].value[2], 0.3f);
  auto err = [&](const std::string& a) {
    try {
      applyOverride(f, a);
    } catch (const ToolError& e) {
      return (e.file().empty() ? "" : e.file() + ": ") + e.what();
    }
    return std::string();
  };
  EXPECT_EQ(err("m=1").rfind("blinn.brdf: --param m=1: no parameter 'm' (parameters: n, divide_by_NdotL, Kd)", 0), 0u);
  EXPECT_EQ(err("n=2000").rfind("blinn.brdf:7: --param n=2000: outside the range [1, 1000]", 0), 0u);
  EXPECT_EQ(err("n=abc").rfind("blinn.brdf:7: --param n=abc: malformed number", 0), 0u);
  EXPECT_EQ(err("divide_by_NdotL=2").rfind("blinn.brdf:8:", 0), 0u);
  EXPECT_EQ(err("Kd=1,2").rfind("blinn.brdf:9:", 0), 0u);
  EXPECT_EQ(err("n").rfind("blinn.brdf: --param n: expected name=value", 0), 0u);
}

// Many random mutations of valid files: each parses or throws a ToolError with
// a `t.brdf:N:` line; nothing crashes or hangs (ctest's timeout catches a hang).
TEST(BrdfParser, FuzzedFilesNeverCrash) {
  const std::string seedText = kUpstream;
  const std::vector<std::string> fragments = {"::begin shader\n",
                                              "::end shader\n",
                                              "::begin parameters\n",
                                              "::end parameters\n",
                                              "float",
                                              " nan ",
                                              "1e40",
                                              "\n",
                                              "#",
                                              "{",
                                              "}",
                                              "(",
                                              "/*",
                                              "*/",
                                              "bool x 1\n",
                                              "\\\n",
                                              "\0",
                                              "\r"};
  std::mt19937 rng(12345);
  int parsed = 0, rejected = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = seedText;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = s.empty() ? 0 : rng() % s.size();
      switch (rng() % 4) {
        case 0:
          s.erase(pos, 1 + rng() % 20);
          break;
        case 1:
          s.insert(pos, fragments[rng() % fragments.size()]);
          break;
        case 2:
          if (!s.empty()) s[pos] = static_cast<char>(rng() % 256);
          break;
        default:
          s.insert(pos, s.substr(rng() % (s.size() + 1), rng() % 40));
      }
    }
    try {
      analyse(parseBrdfText("t.brdf", s));
      ++parsed;
    } catch (const ToolError& e) {
      ++rejected;
      ASSERT_EQ(std::string(e.what()).rfind("t.brdf:", 0), 0u) << e.what();
      ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(rejected, 100);
}
