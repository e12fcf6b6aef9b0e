// Replays every committed fuzz input through its harness in the normal build:
// the seed corpus (tests/fuzz/corpus/<harness>/) and every input a fuzzer ever
// found a problem with (tests/fuzz/regressions/<harness>/), so a reader that
// breaks again fails here without clang or libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "brdf/assembly.hpp"
#include "brdf/brdf_file.hpp"
#include "brdf/brdfc_format.hpp"
#include "envmap/env_distribution_file.hpp"
#include "fuzz_target.hpp"
#include "image/exr_io.hpp"
#include "measured/mit_table.hpp"
#include "mesh/obj_mesh.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = fs::path(BRDFIBL_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> inputsIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> harnessNames() {
  std::vector<std::string> names;
  for (const auto& [name, harness] : ibl::fuzz::registry()) names.push_back(name);
  return names;
}

class FuzzReplay : public testing::TestWithParam<std::string> {};

void replay(const std::string& harnessName, const std::vector<fs::path>& files) {
  const ibl::fuzz::Harness harness = ibl::fuzz::registry().at(harnessName);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::uint8_t> bytes = bytesOf(file);
    try {
      harness(bytes.data(), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": escaped the reader: " << e.what();
    }
  }
}

TEST_P(FuzzReplay, SeedCorpus) {
  const auto files = inputsIn(kFuzzDir / "corpus" / GetParam());
  EXPECT_FALSE(files.empty()) << "no seed corpus for " << GetParam();
  replay(GetParam(), files);
}

TEST_P(FuzzReplay, Regressions) {
  replay(GetParam(), inputsIn(kFuzzDir / "regressions" / GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Harness, FuzzReplay, testing::ValuesIn(harnessNames()),
                         [](const auto& info) { return info.param; });

// A corpus or regression folder no harness reads would be replayed by nothing.
TEST(FuzzReplayFolders, EveryFolderHasAHarness) {
  for (const char* kind : {"corpus", "regressions"}) {
    if (!fs::is_directory(kFuzzDir / kind)) continue;
    for (const auto& entry : fs::directory_iterator(kFuzzDir / kind))
      EXPECT_TRUE(ibl::fuzz::registry().count(entry.path().filename().string())) << entry.path() << " has no harness";
  }
}

// The seeds are real, valid files (so mutations start from inputs that go all the
// way through a reader); when a format changes, regenerate them with the tools.
TEST(FuzzSeeds, ReadersAcceptEveryFileSeed) {
  const auto text = [](const fs::path& f) {
    const auto b = bytesOf(f);
    return std::string(b.begin(), b.end());
  };
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "brdf_file"))
    EXPECT_NO_THROW(ibl::brdf::analyse(ibl::brdf::parseBrdfText(f.string(), text(f)))) << f;
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "brdfc"))
    EXPECT_NO_THROW(ibl::brdf::parseBrdfc(text(f), f.string())) << f;
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "envcdf"))
    EXPECT_NO_THROW(ibl::parseEnvDistribution(text(f), f.string())) << f;
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "exr_image"))
    EXPECT_NO_THROW(ibl::readExrBytes(text(f), f.string())) << f;
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "obj_mesh"))
    EXPECT_NO_THROW(ibl::mesh::parseObj(f.string(), text(f))) << f;
  for (const fs::path& f : inputsIn(kFuzzDir / "corpus" / "mit"))
    EXPECT_NO_THROW(ibl::measured::parseMitBytes(f.string(), text(f))) << f;
  // The merl seeds are in the harness's own encoding (a mode byte first): replayed above only.
}

}  // namespace
