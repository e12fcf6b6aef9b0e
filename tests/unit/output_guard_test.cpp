// core/output_guard and core/input_file: an output is refused when it is an
// input by any name (the same path, a hard link, a symlink, a path through
// '..', one that does not exist yet), and inputs that are not files are refused.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_guard.hpp"

namespace fs = std::filesystem;

namespace {

class OutputGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    ibl::forgetInputsAndOutputs();
    ibl::guardOutputs(true);
    dir_ = fs::path(::testing::TempDir()) / ("output-guard-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
    std::ofstream(dir_ / "in.exr") << "pixels";
  }
  void TearDown() override {
    ibl::guardOutputs(false);
    ibl::forgetInputsAndOutputs();
    fs::remove_all(dir_);
  }
  bool refused(const fs::path& output) {
    try {
      ibl::refuseOverwritingInput(output);
    } catch (const ibl::ToolError& e) {
      EXPECT_EQ(e.exitCode(), ibl::kExitUsage);
      EXPECT_NE(std::string(e.what()).find("is also an input of this command"), std::string::npos) << e.what();
      return true;
    }
    return false;
  }
  fs::path dir_;
};

TEST_F(OutputGuard, RefusesAnInputByEveryName) {
  { const ibl::InputFile read(dir_ / "in.exr", "image"); }
  fs::create_hard_link(dir_ / "in.exr", dir_ / "hard.exr");
  fs::create_symlink(dir_ / "in.exr", dir_ / "link.exr");
  EXPECT_TRUE(refused(dir_ / "in.exr"));
  EXPECT_TRUE(refused(dir_ / "sub" / ".." / "in.exr"));
  EXPECT_TRUE(refused(dir_ / "hard.exr"));
  EXPECT_TRUE(refused(dir_ / "link.exr"));
  EXPECT_FALSE(refused(dir_ / "out.exr"));
  EXPECT_FALSE(refused(dir_ / "sub" / "in.exr"));
}

// A declared input that does not exist yet (a pattern, a cache to be built) still has a path.
TEST_F(OutputGuard, RefusesAnOutputThatResolvesToADeclaredInputNotYetThere) {
  ibl::noteInput(dir_ / "later.envcdf");
  EXPECT_TRUE(refused(dir_ / "sub" / ".." / "later.envcdf"));
  EXPECT_FALSE(refused(dir_ / "other.envcdf"));
}

TEST_F(OutputGuard, RefusesTheSameOutputTwice) {
  ibl::declareOutput(dir_ / "dup-lambert.exr", "a/lambert.brdf");
  try {
    ibl::declareOutput(dir_ / "sub" / ".." / "dup-lambert.exr", "b/lambert.brdf");
    FAIL() << "a second declaration of the same file was accepted";
  } catch (const ibl::ToolError& e) {
    EXPECT_NE(std::string(e.what()).find("(for a/lambert.brdf and for b/lambert.brdf)"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ibl::declareOutput(dir_ / "dup-ggx.exr", "ggx.brdf"));
}

std::string openError(const fs::path& path) {
  try {
    const ibl::InputFile file(path, "image");
  } catch (const ibl::ToolError& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(OutputGuard, InputsThatAreNotFilesAreRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(openError(dir_ / "fifo"), "is a fifo (named pipe), not a regular file (the image is read as a file)");
  EXPECT_EQ(openError("/dev/zero"), "is a character device, not a regular file (the image is read as a file)");
  EXPECT_EQ(openError(dir_ / "sub"), "is a folder, not the image");
  EXPECT_EQ(openError(dir_ / "missing"), "no such file");
  const ibl::InputFile file(dir_ / "in.exr", "image");
  EXPECT_EQ(file.size(), 6u);
  char bytes[8] = {};
  EXPECT_EQ(file.readAt(bytes, 8, 2), 4u);
  EXPECT_EQ(std::string(bytes, 4), "xels");
}

}  // namespace
