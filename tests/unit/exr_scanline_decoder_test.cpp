// image/exr_scanline_decoder against Imf::InputFile: on every layout it takes
// (none, rle, zips, zip; half, float and mixed channels; 1 to 5 channels; odd
// sizes; data windows away from 0; both line orders) it must decode, and give
// OpenEXR's pixels bit for bit; everything else it must decline; and a damaged
// file must be refused with OpenEXR's own message, as before.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "core/error.hpp"
#include "image/exr_io.hpp"

#include "temp_files.hpp"

using namespace ibl;
namespace fs = std::filesystem;

namespace {

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("brdfibl-exr-scanlines") {}
};

using test::bytesOf;

struct Spec {
  int width = 8, height = 8, originX = 0, originY = 0;
  Imf::Compression compression = Imf::ZIP_COMPRESSION;
  std::vector<std::pair<std::string, Imf::PixelType>> channels;
  bool noise = false;  // random bits (stored raw: they do not compress), else smooth values
  Imf::LineOrder order = Imf::INCREASING_Y;
};

// Writes the file with OpenEXR and returns its bytes.
std::string writeExrFile(const fs::path& path, const Spec& s, unsigned seed) {
  Imf::Header header(Imath::Box2i({0, 0}, {s.width - 1, s.height - 1}),
                     Imath::Box2i({s.originX, s.originY}, {s.originX + s.width - 1, s.originY + s.height - 1}));
  header.compression() = s.compression;
  header.lineOrder() = s.order;
  header.insert("brdfibl:note", Imf::StringAttribute("seed " + std::to_string(seed)));
  std::mt19937 rng(seed);
  const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
  std::vector<std::vector<char>> planes;
  Imf::FrameBuffer fb;
  for (std::size_t c = 0; c < s.channels.size(); ++c) {
    const auto& [name, type] = s.channels[c];
    header.channels().insert(name, Imf::Channel(type));
    const std::size_t bytes = type == Imf::HALF ? 2 : 4;
    planes.emplace_back(n * bytes);
    for (std::size_t p = 0; p < n; ++p) {
      const float smooth = 0.01f * static_cast<float>(p % s.width) + 0.3f * static_cast<float>(c) +
                           (p % 97 == 0 ? 1e4f : 0.0f) + (p % 13 == 0 ? -2.0f : 0.0f);
      if (type == Imf::HALF) {
        const std::uint16_t bits = s.noise ? static_cast<std::uint16_t>(rng()) : half(smooth).bits();
        std::memcpy(&planes[c][p * 2], &bits, 2);
      } else {
        const std::uint32_t bits = s.noise ? static_cast<std::uint32_t>(rng()) : std::bit_cast<std::uint32_t>(smooth);
        std::memcpy(&planes[c][p * 4], &bits, 4);
      }
    }
    // Frame buffer addressed by the data window, as OpenEXR wants.
    char* origin = planes[c].data() -
                   (static_cast<std::ptrdiff_t>(s.originY) * s.width + s.originX) * static_cast<std::ptrdiff_t>(bytes);
    fb.insert(name, Imf::Slice(type, origin, bytes, bytes * s.width));
  }
  {
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(s.height);
  }
  return bytesOf(path);
}

void expectSameImage(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.channels, b.channels) << what;
  EXPECT_EQ(a.channelNames, b.channelNames) << what;
  EXPECT_EQ(a.metadata, b.metadata) << what;
  ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
  EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0)
      << what << ": pixels differ in their bits";
}

std::string refusal(const auto& read) {
  try {
    read();
  } catch (const ToolError& e) {
    return e.what();
  }
  return "";
}

const char* compressionName(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION:
      return "none";
    case Imf::RLE_COMPRESSION:
      return "rle";
    case Imf::ZIPS_COMPRESSION:
      return "zips";
    case Imf::ZIP_COMPRESSION:
      return "zip";
    default:
      return "other";
  }
}

}  // namespace

TEST(ExrScanlineDecoder, DecodesEveryLayoutItTakesAsOpenExrDoes) {
  TempDir dir;
  const std::vector<std::vector<std::pair<std::string, Imf::PixelType>>> channelSets = {
      {{"Y", Imf::HALF}},
      {{"Y", Imf::FLOAT}, {"A", Imf::FLOAT}},
      {{"R", Imf::FLOAT}, {"G", Imf::FLOAT}, {"B", Imf::FLOAT}},
      {{"R", Imf::HALF}, {"G", Imf::HALF}, {"B", Imf::HALF}, {"A", Imf::HALF}},
      {{"R", Imf::HALF}, {"G", Imf::FLOAT}, {"B", Imf::HALF}, {"Z", Imf::FLOAT}, {"A", Imf::FLOAT}},
  };
  const std::vector<std::array<int, 4>> windows = {{1, 1, 0, 0}, {7, 5, -3, 11}, {33, 37, 5, -20}, {64, 32, 0, 0}};
  unsigned seed = 1;
  int decoded = 0;
  for (Imf::Compression c : {Imf::NO_COMPRESSION, Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION})
    for (const auto& channels : channelSets)
      for (const auto& [w, h, x0, y0] : windows)
        for (bool noise : {false, true}) {
          Spec s;
          s.width = w, s.height = h, s.originX = x0, s.originY = y0, s.compression = c, s.channels = channels;
          s.noise = noise;
          s.order = seed % 3 == 0 ? Imf::DECREASING_Y : Imf::INCREASING_Y;
          const std::string what = std::string(compressionName(c)) + " " + std::to_string(channels.size()) +
                                   " channels " + std::to_string(w) + "x" + std::to_string(h) +
                                   (noise ? " noise" : " smooth") + " seed " + std::to_string(seed);
          const std::string bytes = writeExrFile(dir.path / "t.exr", s, seed++);
          const Image reference = readExrBytesWithOpenExr(bytes, "t.exr");
          const std::optional<Image> fast = readExrBytesFast(bytes, "t.exr", 1 + seed % 3);
          ASSERT_TRUE(fast.has_value()) << what << ": declined";
          expectSameImage(*fast, reference, what);
          expectSameImage(readExrBytes(bytes, "t.exr"), reference, what);
          ++decoded;
        }
  EXPECT_EQ(decoded, 4 * 5 * 4 * 2);
}

TEST(ExrScanlineDecoder, DeclinesOtherLayoutsWhichOpenExrStillReads) {
  TempDir dir;
  Spec s;
  s.width = 19, s.height = 40, s.channels = {{"R", Imf::FLOAT}, {"G", Imf::HALF}, {"B", Imf::FLOAT}};
  for (Imf::Compression c : {Imf::PIZ_COMPRESSION, Imf::PXR24_COMPRESSION, Imf::B44_COMPRESSION}) {
    s.compression = c;
    const std::string bytes = writeExrFile(dir.path / "t.exr", s, 7);
    EXPECT_FALSE(readExrBytesFast(bytes, "t.exr", 2).has_value());
    expectSameImage(readExrBytes(bytes, "t.exr"), readExrBytesWithOpenExr(bytes, "t.exr"), "piz/pxr24/b44");
  }
  // A uint channel: declined too.
  s.compression = Imf::ZIP_COMPRESSION;
  s.channels = {{"R", Imf::FLOAT}, {"id", Imf::UINT}};
  const std::string bytes = writeExrFile(dir.path / "u.exr", s, 8);
  EXPECT_FALSE(readExrBytesFast(bytes, "u.exr", 2).has_value());
  expectSameImage(readExrBytes(bytes, "u.exr"), readExrBytesWithOpenExr(bytes, "u.exr"), "uint");
}

// Shipped maps, test inputs and fuzz seeds: every one the fast decoder takes is OpenEXR's, bit for bit.
TEST(ExrScanlineDecoder, AgreesWithOpenExrOnEveryExrInTheTree) {
  int compared = 0, fast = 0;
  for (const char* folder : {"envmaps", "tests", "/usr/share/blender/datafiles/studiolights/world"}) {
    const fs::path root = folder[0] == '/' ? fs::path(folder) : fs::path(BRDFIBL_SOURCE_DIR) / folder;
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".exr") continue;
      const std::string bytes = bytesOf(entry.path());
      const std::string name = entry.path().string();
      std::optional<Image> reference;
      const std::string referenceError = refusal([&] { reference = readExrBytesWithOpenExr(bytes, name); });
      std::optional<Image> ours;
      const std::string ourError = refusal([&] { ours = readExrBytes(bytes, name); });
      EXPECT_EQ(ourError, referenceError) << name;
      if (reference && ours) expectSameImage(*ours, *reference, name);
      if (reference && readExrBytesFast(bytes, name, 2)) ++fast;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
  EXPECT_GT(fast, 5);  // the shipped maps are zip or rle float: the fast decoder takes them
}

// Damage in a chunk: the fast decoder declines, and the refusal (or the image) is OpenEXR's.
TEST(ExrScanlineDecoder, DamagedChunksGetOpenExrsAnswer) {
  TempDir dir;
  for (Imf::Compression c : {Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION}) {
    Spec s;
    s.width = 40, s.height = 33, s.compression = c, s.channels = {{"R", Imf::FLOAT}, {"G", Imf::HALF}};
    const std::string good = writeExrFile(dir.path / "t.exr", s, 3);
    std::mt19937 rng(11);
    int refused = 0;
    for (int trial = 0; trial < 60; ++trial) {
      std::string bad = good;
      // Damage past the first half of the file: chunk data and chunk headers, not the header.
      const std::size_t at = good.size() / 2 + rng() % (good.size() / 2);
      switch (trial % 3) {
        case 0:
          bad[at] = static_cast<char>(bad[at] ^ (1 << (rng() % 8)));
          break;
        case 1:
          bad.resize(at);
          break;
        default:
          bad[at] = static_cast<char>(rng());
          bad[(at + 1) % bad.size()] = static_cast<char>(rng());
          break;
      }
      std::optional<Image> reference, ours;
      const std::string referenceError = refusal([&] { reference = readExrBytesWithOpenExr(bad, "bad.exr"); });
      const std::string ourError = refusal([&] { ours = readExrBytes(bad, "bad.exr"); });
      EXPECT_EQ(ourError, referenceError) << compressionName(c) << " trial " << trial;
      ASSERT_EQ(ours.has_value(), reference.has_value());
      if (ours) expectSameImage(*ours, *reference, "damaged");
      refused += !referenceError.empty();
    }
    EXPECT_GT(refused, 10) << compressionName(c);
  }
}

// From a file (mapped, every core) as from memory.
TEST(ExrScanlineDecoder, FileReadAgreesWithMemory) {
  TempDir dir;
  Spec s;
  s.width = 256, s.height = 128, s.channels = {{"R", Imf::FLOAT}, {"G", Imf::FLOAT}, {"B", Imf::FLOAT}};
  const std::string bytes = writeExrFile(dir.path / "f.exr", s, 5);
  expectSameImage(readExr(dir.path / "f.exr"), readExrBytesWithOpenExr(bytes, "f.exr"), "file");
  EXPECT_NE(refusal([&] { readExr(dir.path / "missing.exr"); }).find("no such file"), std::string::npos);
}
