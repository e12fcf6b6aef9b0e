// core/file_bytes: the one whole-file reader behind the .brdf, .brdfc, OBJ, shader
// and measured-table readers.
#include "core/file_bytes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace {

std::string messageOf(const std::string& path) {
  try {
    ibl::FileBytes bytes(path, "OBJ file");
  } catch (const ibl::ToolError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FileBytes, ReadsEveryByteIncludingNul) {
  const fs::path p = fs::path(::testing::TempDir()) / "file_bytes_nul.bin";
  const std::string content("a\0b\nc", 5);
  std::ofstream(p, std::ios::binary) << content;
  EXPECT_EQ(ibl::FileBytes(p.string(), "OBJ file").view(), content);
  std::ofstream(p, std::ios::binary | std::ios::trunc);
  EXPECT_TRUE(ibl::FileBytes(p.string(), "OBJ file").view().empty());
  fs::remove(p);
}

// A folder opens as a stream on Linux; its "size" once became a huge allocation
// ("out of memory") instead of an error naming the path.
TEST(FileBytes, FolderAndMissingFileAreNamedErrors) {
  const fs::path dir = fs::path(::testing::TempDir()) / "file_bytes_dir";
  fs::create_directories(dir);
  EXPECT_NE(messageOf(dir.string()).find("is a folder, not the OBJ file"), std::string::npos)
      << messageOf(dir.string());
  EXPECT_NE(messageOf((dir / "missing.obj").string()).find("no such file"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
