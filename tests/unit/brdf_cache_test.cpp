// The .brdfc cache round-trips and refuses wrong, truncated, corrupt and stale files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "brdf/brdfc_format.hpp"
#include "brdf/compiled_brdf.hpp"
#include "core/error.hpp"

#include "temp_files.hpp"

using namespace ibl;
using namespace ibl::brdf;
namespace fs = std::filesystem;

namespace {

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("brdfc_test") {}
};

void write(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const char* kBrdf =
    "analytic\n::begin parameters\nfloat rough 0 1 0.5\ncolor tint 1 0.5 0.25\n::end parameters\n"
    "::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return tint * rough / PI; }\n::end shader\n";

std::string refusal(const fs::path& p) {
  try {
    readBrdfc(p.string());
  } catch (const ToolError& e) {
    return e.file() + ": " + e.what();
  }
  return "";
}

}  // namespace

TEST(BrdfCache, RoundTrips) {
  TempDir dir;
  write(dir.path / "a.brdf", kBrdf);
  const CompiledBrdf b = compileBrdfFile((dir.path / "a.brdf").string(), {"rough=0.25"});
  writeBrdfc((dir.path / "a.brdfc").string(), b);
  const CompiledBrdf c = readBrdfc((dir.path / "a.brdfc").string());
  EXPECT_EQ(c.sourcePath, b.sourcePath);
  EXPECT_EQ(c.sourceHash, b.sourceHash);
  ASSERT_EQ(c.parameters.size(), 2u);
  EXPECT_EQ(c.parameters[0].name, "rough");
  EXPECT_FLOAT_EQ(c.parameters[0].value[0], 0.25f);
  EXPECT_FLOAT_EQ(c.parameters[0].defaults[0], 0.5f);
  EXPECT_FLOAT_EQ(c.parameters[1].value[2], 0.25f);
  EXPECT_EQ(c.overrides, std::vector<std::string>{"rough=0.25"});
  EXPECT_EQ(c.provided.brdfLine, 7);
  EXPECT_EQ(c.provided.piLine, 0);
  ASSERT_EQ(c.library.size(), b.library.size());
  for (std::size_t i = 0; i < c.library.size(); ++i) {
    EXPECT_EQ(c.library[i].text, b.library[i].text);
    EXPECT_EQ(c.library[i].firstLine, b.library[i].firstLine);
  }
  EXPECT_EQ(c.shaderHashes, b.shaderHashes);
  // The shader files used are recorded: prelude, provided PI, default sampling.
  ASSERT_EQ(c.shaderHashes.size(), 3u);
  EXPECT_EQ(c.shaderHashes[1].first, "brdf/provide_pi.glsl");
}

TEST(BrdfCache, RefusesWrongTruncatedCorruptAndStale) {
  TempDir dir;
  const fs::path src = dir.path / "a.brdf", cache = dir.path / "a.brdfc";
  write(src, kBrdf);
  writeBrdfc(cache.string(), compileBrdfFile(src.string(), {}));
  const std::string good = read(cache);
  EXPECT_EQ(refusal(cache), "");

  write(cache, "GARBAGE!" + good.substr(8));
  EXPECT_NE(refusal(cache).find("(wrong magic); rebuild it with brdf-compile"), std::string::npos);
  std::string newer = good;
  newer[8] = 2;
  write(cache, newer);
  EXPECT_NE(refusal(cache).find("format version 2, this build reads version 1"), std::string::npos);
  for (std::size_t cut : {std::size_t(5), std::size_t(30), good.size() / 2, good.size() - 1}) {
    write(cache, good.substr(0, cut));
    EXPECT_NE(refusal(cache).find("rebuild"), std::string::npos) << cut;
  }
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x20;
  write(cache, flipped);
  EXPECT_NE(refusal(cache).find("checksum mismatch"), std::string::npos);

  write(cache, good);
  write(src, std::string(kBrdf) + "# edited\n");
  const std::string stale = refusal(cache);
  EXPECT_NE(stale.find("stale: " + fs::absolute(src).lexically_normal().string() + " changed"), std::string::npos)
      << stale;
  EXPECT_NE(stale.find("rebuild it with brdf-compile " + fs::absolute(src).lexically_normal().string() + " -o "),
            std::string::npos)
      << stale;
  fs::remove(src);
  EXPECT_NE(refusal(cache).find("cannot be read"), std::string::npos);
}

// The count check before reading a list must use each item's true minimum size:
// many parameters with one-letter names and an empty library are a valid cache.
TEST(BrdfCache, ParsesManySmallParametersFromBytes) {
  CompiledBrdf b;
  b.sourcePath = "/x.brdf";
  for (int k = 0; k < 8; ++k) {
    Parameter p;
    p.name = std::string(1, static_cast<char>('a' + k));
    p.line = k + 3;
    b.parameters.push_back(p);
  }
  const std::string bytes = brdfcBytes(b);
  const CompiledBrdf c = parseBrdfc(bytes, "small.brdfc");
  ASSERT_EQ(c.parameters.size(), 8u);
  EXPECT_EQ(c.parameters[7].name, "h");
  EXPECT_EQ(c.parameters[7].line, 10);
  EXPECT_EQ(brdfcBytes(c), bytes);
}
