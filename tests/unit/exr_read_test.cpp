// EXR reading from a file and from memory gives the same image, and both refuse a
// header attribute that claims more bytes than the file holds before allocating it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "image/exr_io.hpp"
#include "image/image_io.hpp"

#include "temp_files.hpp"

using namespace ibl;
namespace fs = std::filesystem;

namespace {

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("brdfibl-exr-read") {}
};

using test::bytesOf;

std::string refusal(const auto& read) {
  try {
    read();
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ExrRead, FileAndMemoryAgreeAndRefuseAnOversizedAttribute) {
  TempDir dir;
  Image image(3, 2, 3);
  for (std::size_t k = 0; k < image.pixels.size(); ++k) image.pixels[k] = 0.5f * static_cast<float>(k);
  image.metadata["brdfibl:note"] = "twelve bytes";
  writeImage(dir.path / "a.exr", image);
  const std::string bytes = bytesOf(dir.path / "a.exr");

  const Image fromFile = readImage(dir.path / "a.exr");
  const Image fromMemory = readExrBytes(bytes, "a.exr");
  EXPECT_EQ(fromFile.pixels, image.pixels);
  EXPECT_EQ(fromMemory.pixels, image.pixels);
  EXPECT_EQ(fromMemory.metadata.at("brdfibl:note"), "twelve bytes");

  // The attribute's size field (4 bytes before its value) set to 2^31 - 1.
  const std::size_t value = bytes.find("twelve bytes");
  ASSERT_NE(value, std::string::npos);
  std::string bad = bytes;
  bad.replace(value - 4, 4, std::string("\xff\xff\xff\x7f", 4));
  std::ofstream(dir.path / "bad.exr", std::ios::binary) << bad;
  EXPECT_NE(refusal([&] {
              readImage(dir.path / "bad.exr");
            }).find("'brdfibl:note' (2147483647 bytes) runs past the end of the file"),
            std::string::npos);
  EXPECT_NE(refusal([&] { readExrBytes(bad, "bad.exr"); }).find("(2147483647 bytes) runs past the end"),
            std::string::npos);
  // Cut short, the file is refused by OpenEXR itself, from memory as from disk.
  EXPECT_NE(refusal([&] { readExrBytes(std::string_view(bytes).substr(0, bytes.size() / 2), "half.exr"); }), "");
}
