// The .envcdf cache: round trip, and each way a reader must refuse a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "env_test_maps.hpp"
#include "envmap/env_distribution_file.hpp"

using namespace ibl;
namespace fs = std::filesystem;

namespace {

class EnvCacheFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("envcdf-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path path(const std::string& name) const { return dir_ / name; }

  std::vector<char> bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
  }
  void write(const fs::path& p, const std::vector<char>& b) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(b.data(), std::streamsize(b.size()));
  }
  // The message of the ToolError reading p throws (and that it names p); the
  // in-memory reader (parseEnvDistribution, what the fuzzer drives) must say the same.
  std::string readError(const fs::path& p) {
    std::string fromMemory;
    try {
      parseEnvDistribution(bytes(p), p.string());
    } catch (const ToolError& e) {
      fromMemory = e.what();
    }
    try {
      readEnvDistribution(p);
    } catch (const ToolError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_EQ(fromMemory, e.what());
      return e.what();
    }
    ADD_FAILURE() << p << " was accepted";
    return "";
  }

  fs::path dir_;
};

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_F(EnvCacheFile, RoundTripKeepsEverything) {
  const CubeMap cube = test::hashedCube(6, 0.0f, 1.0f, 8);
  const EnvDistribution d = buildEnvDistribution(cube, "maps/sky.exr", {EnvWeighting::Max, true, 1});
  writeEnvDistribution(path("a.envcdf"), d);
  const EnvDistribution r = readEnvDistribution(path("a.envcdf"));
  EXPECT_EQ(r.info.source, "maps/sky.exr");
  EXPECT_EQ(r.info.sourceHash, cubeHash(cube));
  EXPECT_EQ(r.info.faceSize, 6);
  EXPECT_EQ(r.info.channels, 3);
  EXPECT_EQ(r.info.weighting, EnvWeighting::Max);
  EXPECT_TRUE(r.info.misCompensated);
  EXPECT_EQ(r.info.totalPower, d.info.totalPower);
  EXPECT_EQ(r.info.sampledPower, d.info.sampledPower);
  EXPECT_EQ(r.info.compensationMean, d.info.compensationMean);
  EXPECT_EQ(r.info.buildOptions, d.info.buildOptions);
  ASSERT_EQ(r.table.size(), d.table.size());
  EXPECT_EQ(std::memcmp(r.table.data(), d.table.data(), d.table.size() * sizeof(AliasCell)), 0);
  EXPECT_EQ(fs::file_size(path("a.envcdf")) % 16, 0u);
  EXPECT_NO_THROW(checkDistributionMatches(r.info, path("a.envcdf"), cube, "maps/sky.exr"));
  // Only the file itself is left in the folder: the temporary was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(EnvCacheFile, BlackMapRoundTripsAsZeroPower) {
  const EnvDistribution d = buildEnvDistribution(CubeMap(4, 3), "black.exr", {});
  writeEnvDistribution(path("b.envcdf"), d);
  const EnvDistribution r = readEnvDistribution(path("b.envcdf"));
  EXPECT_TRUE(r.info.uniformFallback());
  EXPECT_EQ(r.info.totalPower, 0.0);
  EXPECT_TRUE(r.table.empty());
  EXPECT_FLOAT_EQ(pdfEnv(r, {0, 0, 1}), float(1 / (4 * M_PI)));
}

TEST_F(EnvCacheFile, RefusesAnotherMap) {
  const CubeMap cube = test::hashedCube(6, 0.0f, 1.0f, 8);
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(cube, "sky.exr", {}));
  const EnvDistribution r = readEnvDistribution(path("a.envcdf"));
  CubeMap other = cube;
  other.faces[5][17] += 1e-3f;  // one value of one texel
  try {
    checkDistributionMatches(r.info, path("a.envcdf"), other, "sky2.exr");
    FAIL() << "a distribution of another map was accepted";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), path("a.envcdf").string());
    EXPECT_TRUE(contains(e.what(), "another environment map")) << e.what();
    EXPECT_TRUE(contains(e.what(), "envcdf build sky2.exr -o " + path("a.envcdf").string())) << e.what();
  }
  EXPECT_THROW(checkDistributionMatches(r.info, path("a.envcdf"), test::hashedCube(7, 0.0f, 1.0f, 8), "x"), ToolError);
}

TEST_F(EnvCacheFile, RendererLoadChecksMapAndMode) {
  const CubeMap cube = test::hashedCube(5, 0.0f, 1.0f, 9);
  writeEnvDistribution(path("m.envcdf"), buildEnvDistribution(cube, "sky.exr", {EnvWeighting::Luminance, true, 1}));
  EXPECT_EQ(loadEnvDistributionFor(path("m.envcdf"), cube, "sky.exr", "mis").table.size(), 6u * 25u);
  EXPECT_THROW(loadEnvDistributionFor(path("m.envcdf"), cube, "sky.exr", "env-is"), ToolError);
  EXPECT_THROW(loadEnvDistributionFor(path("m.envcdf"), test::hashedCube(5, 0.0f, 1.0f, 10), "b.exr", "mis"),
               ToolError);
}

TEST_F(EnvCacheFile, RefusesWrongMagic) {
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(test::hashedCube(2, 0.0f, 1.0f, 1), "m", {}));
  std::vector<char> b = bytes(path("a.envcdf"));
  b[3] = 'X';
  write(path("bad.envcdf"), b);
  const std::string msg = readError(path("bad.envcdf"));
  EXPECT_TRUE(contains(msg, "wrong magic")) << msg;
  EXPECT_TRUE(contains(msg, "envcdf build")) << msg;
  write(path("empty.envcdf"), {});
  EXPECT_TRUE(contains(readError(path("empty.envcdf")), "truncated"));
}

TEST_F(EnvCacheFile, RefusesNewerVersion) {
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(test::hashedCube(2, 0.0f, 1.0f, 1), "m", {}));
  std::vector<char> b = bytes(path("a.envcdf"));
  const std::uint32_t v = kEnvCdfVersion + 1;
  std::memcpy(b.data() + 8, &v, 4);
  write(path("new.envcdf"), b);
  const std::string msg = readError(path("new.envcdf"));
  EXPECT_TRUE(contains(msg, "format version " + std::to_string(v) + ", newer")) << msg;
  EXPECT_TRUE(contains(msg, "rebuild")) << msg;
}

// Version 1 files hashed the source in one chain: refused as older, not as "another map".
TEST_F(EnvCacheFile, RefusesOlderVersion) {
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(test::hashedCube(2, 0.0f, 1.0f, 1), "m", {}));
  std::vector<char> b = bytes(path("a.envcdf"));
  const std::uint32_t v = kEnvCdfVersion - 1;
  std::memcpy(b.data() + 8, &v, 4);
  write(path("old.envcdf"), b);
  const std::string msg = readError(path("old.envcdf"));
  EXPECT_TRUE(contains(msg, "format version " + std::to_string(v) + ", older")) << msg;
  EXPECT_TRUE(contains(msg, "rebuild")) << msg;
}

// The source hash notices a change of any single float, wherever it is (first and last
// words, every lane of a row, row and face boundaries), and two floats trading places.
TEST_F(EnvCacheFile, HashNoticesEveryChangedValue) {
  const int F = 5;
  const CubeMap cube = test::hashedCube(F, 0.0f, 1.0f, 3);
  const std::uint64_t h = cubeHash(cube);
  std::size_t unnoticed = 0, checked = 0;
  for (int face = 0; face < 6; ++face)
    for (std::size_t k = 0; k < cube.faces[face].size(); ++k) {
      CubeMap other = cube;
      other.faces[face][k] = std::nextafter(other.faces[face][k], 2.0f);  // the smallest change a float allows
      unnoticed += cubeHash(other) == h;
      ++checked;
    }
  EXPECT_EQ(checked, 6u * F * F * 3);
  EXPECT_EQ(unnoticed, 0u);
  CubeMap swapped = cube;
  std::swap(swapped.faces[2][0], swapped.faces[2][1]);
  EXPECT_NE(cubeHash(swapped), h);
  CubeMap rows = cube;  // two whole rows trading places
  std::swap_ranges(rows.faces[3].begin(), rows.faces[3].begin() + 3 * F, rows.faces[3].begin() + 3 * F);
  EXPECT_NE(cubeHash(rows), h);
}

TEST_F(EnvCacheFile, RefusesTruncatedAndOverlongFiles) {
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(test::hashedCube(3, 0.0f, 1.0f, 1), "m", {}));
  const std::vector<char> b = bytes(path("a.envcdf"));
  for (std::size_t keep :
       {std::size_t(0), std::size_t(6), std::size_t(40), std::size_t(90), b.size() - 16, b.size() - 1}) {
    write(path("t.envcdf"), std::vector<char>(b.begin(), b.begin() + std::ptrdiff_t(keep)));
    const std::string msg = readError(path("t.envcdf"));
    EXPECT_TRUE(contains(msg, keep < 8 ? "wrong magic" : "truncated") || contains(msg, "truncated"))
        << keep << ": " << msg;
  }
  std::vector<char> longer = b;
  longer.push_back(0);
  write(path("l.envcdf"), longer);
  EXPECT_TRUE(contains(readError(path("l.envcdf")), "after the table"));
}

TEST_F(EnvCacheFile, RefusesAnAliasOutsideTheTable) {
  writeEnvDistribution(path("a.envcdf"), buildEnvDistribution(test::hashedCube(2, 0.0f, 1.0f, 1), "m", {}));
  std::vector<char> b = bytes(path("a.envcdf"));
  const std::uint32_t bad = 24;
  std::memcpy(b.data() + (b.size() - 16), &bad, 4);  // the last cell's alias
  write(path("c.envcdf"), b);
  EXPECT_TRUE(contains(readError(path("c.envcdf")), "corrupt"));
}

// An empty file is only truncated (and its empty buffer is never handed to memcmp).
TEST_F(EnvCacheFile, RefusesAnEmptyFile) {
  write(path("empty.envcdf"), {});
  EXPECT_TRUE(contains(readError(path("empty.envcdf")), "is truncated (0 bytes")) << readError(path("empty.envcdf"));
}

// A folder opens as a stream; it read as a file of wrong magic.
TEST_F(EnvCacheFile, RefusesAFolder) {
  std::filesystem::create_directories(path("folder.envcdf"));
  std::string message;
  try {
    readEnvDistribution(path("folder.envcdf"));
  } catch (const ToolError& e) {
    message = std::string(e.file()) + ": " + e.what();
  }
  EXPECT_TRUE(contains(message, "folder.envcdf: is a folder, not the distribution file")) << message;
}

TEST_F(EnvCacheFile, InMemoryReaderGivesTheSameDistribution) {
  const EnvDistribution d = buildEnvDistribution(test::hashedCube(3, 0.0f, 1.0f, 2), "m.exr", {});
  writeEnvDistribution(path("a.envcdf"), d);
  const EnvDistribution r = parseEnvDistribution(bytes(path("a.envcdf")), "a.envcdf");
  EXPECT_EQ(r.info.source, "m.exr");
  EXPECT_EQ(r.info.sourceHash, d.info.sourceHash);
  EXPECT_EQ(r.info.sampledPower, d.info.sampledPower);
  ASSERT_EQ(r.table.size(), d.table.size());
  EXPECT_EQ(std::memcmp(r.table.data(), d.table.data(), d.table.size() * sizeof(AliasCell)), 0);
}
