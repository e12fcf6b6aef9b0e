// The EXR header walk and allocation bounds (image/exr_header_walk, exr_header_check):
// the walk ends where OpenEXR's own Header::readFrom ends for every attribute type,
// also with tampered sizes; the chunk counts are OpenEXR's; files OpenEXR writes pass,
// and headers that claim more than the file can hold are refused with one line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenEXR/ImfBoxAttribute.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfDeepImageStateAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFloatVectorAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfKeyCodeAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOpaqueAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPreviewImageAttribute.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenEXR/ImfTileDescriptionAttribute.h>
#include <OpenEXR/ImfTiledInputFile.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.hpp"
#include "image/exr_header_check.hpp"
#include "image/exr_header_walk.hpp"
#include "image/exr_io.hpp"

#include "temp_files.hpp"

using namespace ibl;
namespace fs = std::filesystem;

namespace {

class Memory final : public Imf::IStream {
 public:
  explicit Memory(const std::string& bytes) : Imf::IStream("memory"), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || pos_ > bytes_.size() || std::size_t(n) > bytes_.size() - pos_)
      throw std::runtime_error("unexpected end of file");
    std::memcpy(c, bytes_.data() + pos_, std::size_t(n));
    pos_ += std::size_t(n);
    return pos_ < bytes_.size();
  }
  std::uint64_t tellg() override { return pos_; }
  void seekg(std::uint64_t p) override { pos_ = p; }

 private:
  std::string bytes_;
  std::uint64_t pos_ = 0;
};

class MemoryOut final : public Imf::OStream {
 public:
  MemoryOut() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (pos_ + n > bytes.size()) bytes.resize(pos_ + n);
    std::memcpy(bytes.data() + pos_, c, std::size_t(n));
    pos_ += std::size_t(n);
  }
  std::uint64_t tellp() override { return pos_; }
  void seekp(std::uint64_t p) override { pos_ = p; }
  std::string bytes;

 private:
  std::uint64_t pos_ = 0;
};

std::string u32(std::uint32_t v) {
  return {reinterpret_cast<const char*>(&v), 4};
}

// Magic, version 2 (single part, scan lines), then a header OpenEXR wrote.
std::string fileStart(const Imf::Header& header) {
  MemoryOut out;
  header.writeTo(out, false);
  return u32(20000630) + u32(2) + out.bytes;
}

// Where OpenEXR's own header reader stops, or npos where it throws.
std::size_t openExrEnd(const std::string& bytes) {
  try {
    Memory in(bytes);
    in.seekg(8);
    Imf::Header h;
    int version = 2;
    h.readFrom(in, version);
    return in.tellg();
  } catch (const std::exception&) {
    return std::string::npos;
  }
}

// Where the walk stops, or npos where it refuses.
std::size_t walkEnd(const std::string& bytes, std::string* message = nullptr) {
  try {
    Memory in(bytes);
    const auto headers = walkExrHeaders(in, bytes.size(), "t.exr");
    return headers ? headers->end : std::string::npos;
  } catch (const ToolError& e) {
    if (message) *message = e.what();
    return std::string::npos;
  }
}

// Offsets of each attribute's size field in a header OpenEXR wrote (declared = content there).
std::vector<std::size_t> sizeFields(const std::string& bytes) {
  std::vector<std::size_t> at;
  for (std::size_t p = 8; bytes[p] != '\0';) {
    p = bytes.find('\0', p) + 1;  // name
    p = bytes.find('\0', p) + 1;  // type
    at.push_back(p);
    std::int32_t size;
    std::memcpy(&size, bytes.data() + p, 4);
    p += 4 + std::size_t(size);
  }
  return at;
}

Imf::Header everyAttributeType() {
  Imf::Header h(5, 3);
  h.channels().insert("R", Imf::Channel(Imf::HALF));
  h.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  h.insert("b2f", Imf::Box2fAttribute(Imath::Box2f({0, 0}, {1, 1})));
  h.insert("chroma", Imf::ChromaticitiesAttribute(Imf::Chromaticities()));
  h.insert("deep", Imf::DeepImageStateAttribute(Imf::DIS_TIDY));
  h.insert("dbl", Imf::DoubleAttribute(2.5));
  h.insert("env", Imf::EnvmapAttribute(Imf::ENVMAP_LATLONG));
  h.insert("fv", Imf::FloatVectorAttribute({1.f, 2.f, 3.f}));
  h.insert("i", Imf::IntAttribute(7));
  h.insert("key", Imf::KeyCodeAttribute(Imf::KeyCode(1, 2, 3, 4, 5, 4, 64)));
  h.insert("m33f", Imf::M33fAttribute(Imath::M33f()));
  h.insert("m33d", Imf::M33dAttribute(Imath::M33d()));
  h.insert("m44f", Imf::M44fAttribute(Imath::M44f()));
  h.insert("m44d", Imf::M44dAttribute(Imath::M44d()));
  h.insert("preview", Imf::PreviewImageAttribute(Imf::PreviewImage(3, 2)));
  h.insert("rat", Imf::RationalAttribute(Imf::Rational(24000, 1001)));
  h.insert("str", Imf::StringAttribute("twelve bytes"));
  h.insert("sv", Imf::StringVectorAttribute({"a", "", "three"}));
  h.insert("td", Imf::TileDescriptionAttribute(Imf::TileDescription(8, 4, Imf::MIPMAP_LEVELS, Imf::ROUND_UP)));
  h.insert("tc", Imf::TimeCodeAttribute(Imf::TimeCode(1, 2, 3, 4)));
  h.insert("v2i", Imf::V2iAttribute({1, 2}));
  h.insert("v2d", Imf::V2dAttribute({1, 2}));
  h.insert("v3i", Imf::V3iAttribute({1, 2, 3}));
  h.insert("v3f", Imf::V3fAttribute({1, 2, 3}));
  h.insert("v3d", Imf::V3dAttribute({1, 2, 3}));
  return h;
}

std::string refusal(const std::string& bytes) {
  try {
    readExrBytes(bytes, "t.exr");
  } catch (const ToolError& e) {
    EXPECT_EQ(e.file(), "t.exr");
    return e.what();
  }
  return "";
}

using test::bytesOf;

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("brdfibl-exr-check") {}
};

// A W x H RGB half image written by OpenEXR with `compression`, as bytes.
std::string scanLineFile(const TempDir& dir, int w, int h, Imf::Compression compression) {
  Imf::Header header(w, h);
  header.compression() = compression;
  std::vector<half> pixels(std::size_t(w) * h * 3);
  for (std::size_t k = 0; k < pixels.size(); ++k) pixels[k] = half(float(k % 7) * 0.25f);
  Imf::FrameBuffer fb;
  for (int c = 0; c < 3; ++c) {
    header.channels().insert(std::string(1, "RGB"[c]), Imf::Channel(Imf::HALF));
    fb.insert(std::string(1, "RGB"[c]),
              Imf::Slice(Imf::HALF, reinterpret_cast<char*>(pixels.data() + c), 6, std::size_t(6) * w));
  }
  const fs::path path = dir.path / "s.exr";
  {
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  }
  return bytesOf(path);
}

std::string tiledFile(const TempDir& dir, int w, int h, const Imf::TileDescription& tiles) {
  Imf::Header header(w, h);
  header.setTileDescription(tiles);
  header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  const fs::path path = dir.path / "t.exr";
  {
    Imf::TiledOutputFile file(path.c_str(), header);
    std::vector<float> pixels(std::size_t(w) * h, 0.5f);
    for (int ly = 0; ly < file.numYLevels(); ++ly)
      for (int lx = 0; lx < file.numXLevels(); ++lx) {
        if (tiles.mode != Imf::RIPMAP_LEVELS && lx != ly) continue;
        Imf::FrameBuffer fb;
        fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()), 4,
                                  std::size_t(4) * file.levelWidth(lx)));
        file.setFrameBuffer(fb);
        file.writeTiles(0, file.numXTiles(lx) - 1, 0, file.numYTiles(ly) - 1, lx, ly);
      }
  }
  return bytesOf(path);
}

void setI32(std::string& bytes, std::size_t at, std::int32_t v) {
  std::memcpy(bytes.data() + at, &v, 4);
}

// The offset of an attribute's value in a file (after its name, type and size).
std::size_t valueOf(const std::string& bytes, const std::string& name, const std::string& type) {
  const std::string key = name + '\0' + type + '\0';
  const std::size_t at = bytes.find(key);
  EXPECT_NE(at, std::string::npos) << name;
  return at + key.size() + 4;
}

}  // namespace

TEST(ExrHeaderWalk, EndsWhereOpenExrEndsForEveryAttributeType) {
  const std::string bytes = fileStart(everyAttributeType());
  ASSERT_NE(openExrEnd(bytes), std::string::npos);
  EXPECT_EQ(walkEnd(bytes), openExrEnd(bytes));
}

// Each attribute's declared size one more or one less: the walk refuses it, or it
// ends where OpenEXR ends (the types OpenEXR reads by their declared size).
TEST(ExrHeaderWalk, NeverPartsWaysWithOpenExrOnTamperedSizes) {
  const std::string good = fileStart(everyAttributeType()) + std::string(64, '\0');
  int refused = 0, followed = 0;
  for (const std::size_t at : sizeFields(good))
    for (const int delta : {-1, 1, 4}) {
      std::string bad = good;
      std::int32_t size;
      std::memcpy(&size, bad.data() + at, 4);
      if (size + delta < 0) continue;
      setI32(bad, at, size + delta);
      const std::size_t ours = walkEnd(bad);
      SCOPED_TRACE("size field at " + std::to_string(at) + ", delta " + std::to_string(delta));
      if (ours == std::string::npos) {
        ++refused;
      } else {
        ++followed;
        EXPECT_EQ(ours, openExrEnd(bad));
      }
    }
  EXPECT_GT(refused, 20);
  EXPECT_GT(followed, 0);
}

TEST(ExrHeaderWalk, RefusesTheChannelListThatDeclaresLessThanItHolds) {
  // The fuzz finding (tests/fuzz/regressions/exr_image/oom-chlist-size-desync.exr): 51 declared, 52 held.
  const std::string bytes =
      bytesOf(fs::path(BRDFIBL_SOURCE_DIR) / "tests/fuzz/regressions/exr_image/oom-chlist-size-desync.exr");
  ASSERT_FALSE(bytes.empty());
  EXPECT_NE(refusal(bytes).find("'channels' of type 'chlist' declares 51 bytes, OpenEXR reads 55"), std::string::npos)
      << refusal(bytes);
}

TEST(ExrHeaderWalk, RefusesPreviewsAndStringVectorsLargerThanTheFile) {
  Imf::Header h(4, 4);
  h.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  h.insert("preview", Imf::PreviewImageAttribute(Imf::PreviewImage(2, 2)));
  h.insert("sv", Imf::StringVectorAttribute({"abc"}));
  std::string bytes = fileStart(h);
  std::string big = bytes;
  setI32(big, valueOf(big, "preview", "preview"), 100000);  // width: 100000 x 2 x 4 bytes
  std::string message;
  EXPECT_EQ(walkEnd(big, &message), std::string::npos);
  EXPECT_NE(message.find("100000 x 2 preview"), std::string::npos) << message;
  std::string sv = bytes;
  setI32(sv, valueOf(sv, "sv", "stringvector"), 1 << 30);
  EXPECT_EQ(walkEnd(sv, &message), std::string::npos);
  EXPECT_NE(message.find("a string of 1073741824 bytes"), std::string::npos) << message;
}

TEST(ExrHeaderCheck, ScanLineChunkCountsAreOpenExrs) {
  TempDir dir;
  for (int c = 0; c < Imf::NUM_COMPRESSION_METHODS; ++c) {
    const auto compression = static_cast<Imf::Compression>(c);
    const std::string bytes = scanLineFile(dir, 3, 300, compression);
    Memory in(bytes);
    const auto headers = walkExrHeaders(in, bytes.size(), "s.exr");
    ASSERT_TRUE(headers);
    // The offset table starts right after the header; its first entry points just past it.
    std::uint64_t first;
    std::memcpy(&first, bytes.data() + headers->end, 8);
    EXPECT_EQ(exrChunkCount(headers->parts.at(0), false), (first - headers->end) / 8) << "compression " << c;
    EXPECT_NO_THROW(checkExrAllocations(*headers, bytes.size(), "s.exr")) << "compression " << c;
    EXPECT_NO_THROW(readExrBytes(bytes, "s.exr")) << "compression " << c;
  }
}

TEST(ExrHeaderCheck, TiledChunkCountsAreOpenExrs) {
  TempDir dir;
  for (const auto& tiles :
       {Imf::TileDescription(8, 8, Imf::ONE_LEVEL), Imf::TileDescription(4, 8, Imf::MIPMAP_LEVELS, Imf::ROUND_UP),
        Imf::TileDescription(8, 4, Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN),
        Imf::TileDescription(4, 4, Imf::RIPMAP_LEVELS, Imf::ROUND_UP), Imf::TileDescription(64, 64, Imf::ONE_LEVEL)}) {
    const std::string bytes = tiledFile(dir, 37, 13, tiles);
    Imf::TiledInputFile file((dir.path / "t.exr").c_str());
    std::uint64_t expected = 0;
    for (int ly = 0; ly < file.numYLevels(); ++ly)
      for (int lx = 0; lx < file.numXLevels(); ++lx)
        if (file.isValidLevel(lx, ly)) expected += std::uint64_t(file.numXTiles(lx)) * file.numYTiles(ly);
    Memory in(bytes);
    const auto headers = walkExrHeaders(in, bytes.size(), "t.exr");
    ASSERT_TRUE(headers);
    EXPECT_EQ(exrChunkCount(headers->parts.at(0), true), expected) << tiles.xSize << " " << tiles.mode;
    EXPECT_NO_THROW(checkExrAllocations(*headers, bytes.size(), "t.exr"));
    EXPECT_NO_THROW(readExrBytes(bytes, "t.exr"));
  }
}

TEST(ExrHeaderCheck, RefusesADataWindowTheFileCannotHold) {
  TempDir dir;
  // Uncompressed, twice the rows the file holds: the decoded bound (1 to 1) refuses it.
  std::string none = scanLineFile(dir, 4, 8, Imf::NO_COMPRESSION);
  setI32(none, valueOf(none, "dataWindow", "box2i") + 12, 15);
  EXPECT_NE(refusal(none).find("more than 'none' compression (at most 1 to 1) can store"), std::string::npos)
      << refusal(none);
  // zip, a billion rows: more chunks than the file holds offsets for.
  std::string zip = scanLineFile(dir, 4, 8, Imf::ZIP_COMPRESSION);
  setI32(zip, valueOf(zip, "dataWindow", "box2i") + 12, 1 << 30);
  EXPECT_NE(refusal(zip).find("chunks (4 x 1073741825 pixels, zip) need more 8-byte offsets"), std::string::npos)
      << refusal(zip);
  // zip, as many rows as offsets fit but far more pixels than deflate can hold.
  std::string wide = scanLineFile(dir, 4, 8, Imf::ZIP_COMPRESSION);
  setI32(wide, valueOf(wide, "dataWindow", "box2i") + 8, 1 << 28);
  EXPECT_NE(refusal(wide).find("more than 'zip' compression (at most 1032 to 1)"), std::string::npos) << refusal(wide);
}

TEST(ExrHeaderCheck, RefusesHugeTilesChunkCountsAndSubsampling) {
  TempDir dir;
  std::string tiled = tiledFile(dir, 37, 13, Imf::TileDescription(8, 8, Imf::ONE_LEVEL));
  setI32(tiled, valueOf(tiled, "tiles", "tiledesc"), 1 << 20);
  setI32(tiled, valueOf(tiled, "tiles", "tiledesc") + 4, 1 << 20);
  EXPECT_NE(refusal(tiled).find("a tile of 1048576 x 1048576 pixels"), std::string::npos) << refusal(tiled);

  Imf::Header h(4, 4);
  h.channels().insert("Y", Imf::Channel(Imf::FLOAT, 2, 2));
  h.insert("chunkCount", Imf::IntAttribute(1));  // 4 rows, zip: one 16-line chunk
  std::string bytes = fileStart(h) + std::string(256, '\0');
  EXPECT_NE(refusal(bytes).find("channel 'Y' is subsampled (2 x 2)"), std::string::npos) << refusal(bytes);
  h.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  bytes = fileStart(h) + std::string(256, '\0');
  // The header passes (what follows it is OpenEXR's business).
  EXPECT_EQ(refusal(bytes).find("chunkCount"), std::string::npos) << refusal(bytes);
  setI32(bytes, valueOf(bytes, "chunkCount", "int"), 1 << 30);
  EXPECT_NE(refusal(bytes).find("'chunkCount' attribute says 1073741824 chunks, the layout has 1"), std::string::npos)
      << refusal(bytes);
}

// OpenEXR 3.1 decodes a chunk of data size 0 from a stale buffer (two reads of one
// such file gave different pixels): the chunk table is checked before it reads.
TEST(ExrHeaderCheck, RefusesMissingEmptyAndStrayChunks) {
  TempDir dir;
  const std::string good = scanLineFile(dir, 4, 40, Imf::ZIP_COMPRESSION);  // 3 chunks of 16 lines
  Memory in(good);
  const std::uint64_t table = walkExrHeaders(in, good.size(), "t.exr")->end;
  std::uint64_t second;
  std::memcpy(&second, good.data() + table + 8, 8);
  std::string empty = good;
  setI32(empty, second + 4, 0);  // chunk 1's data size
  EXPECT_NE(refusal(empty).find("chunk 1 of 3 has a data size of 0 bytes"), std::string::npos) << refusal(empty);
  std::string missing = good;
  std::memset(missing.data() + table + 16, 0, 8);  // chunk 2's offset
  EXPECT_NE(refusal(missing).find("chunk 2 of 3 is missing (offset 0"), std::string::npos) << refusal(missing);
  std::string stray = good;
  const std::uint64_t past = good.size() + 100;
  std::memcpy(stray.data() + table, &past, 8);
  EXPECT_NE(refusal(stray).find("chunk 0 of 3 is at offset"), std::string::npos) << refusal(stray);
  std::string overlong = good;
  setI32(overlong, second + 4, 1 << 30);
  EXPECT_NE(refusal(overlong).find("past the end of the file"), std::string::npos) << refusal(overlong);
  EXPECT_EQ(refusal(good), "");
}

namespace {

// Two scan-line parts of W x H RGB half pixels ("a" and "b"), written by OpenEXR's multi-part writer.
std::string multiPartFile(const TempDir& dir, int w, int h) {
  std::vector<Imf::Header> headers;
  for (const char* partName : {"a", "b"}) {
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.setName(partName);
    header.setType("scanlineimage");
    for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
    headers.push_back(header);
  }
  const fs::path path = dir.path / "m.exr";
  {
    Imf::MultiPartOutputFile file(path.c_str(), headers.data(), 2);
    std::vector<half> pixels(std::size_t(w) * h * 3);
    for (int p = 0; p < 2; ++p) {
      for (std::size_t k = 0; k < pixels.size(); ++k) pixels[k] = half(float((k + p) % 7) * 0.25f);
      Imf::OutputPart part(file, p);
      Imf::FrameBuffer fb;
      for (int c = 0; c < 3; ++c)
        fb.insert(std::string(1, "RGB"[c]),
                  Imf::Slice(Imf::HALF, reinterpret_cast<char*>(pixels.data() + c), 6, std::size_t(6) * w));
      part.setFrameBuffer(fb);
      part.writePixels(h);
    }
  }
  return bytesOf(path);
}

}  // namespace

// A multi-part file is refused by name: OpenEXR 3.1 read part 0 of one whose chunk 1
// declares a data size of 0 without an error, 192 of its 480 values (that chunk's
// 16 rows) not the file's; the single-part chunk-table check does not cover the
// multi-part layout, and no tool needs more than one part.
TEST(ExrHeaderCheck, RefusesMultiPartFilesByName) {
  TempDir dir;
  const std::string good = multiPartFile(dir, 4, 40);
  Memory in(good);
  const auto headers = walkExrHeaders(in, good.size(), "m.exr");
  ASSERT_TRUE(headers);
  ASSERT_EQ(headers->parts.size(), 2u);
  EXPECT_NO_THROW(checkExrAllocations(*headers, good.size(), "m.exr"));  // within the file's bounds
  EXPECT_NE(refusal(good).find("cannot read EXR: a multi-part file (2 parts); only single-part EXR files are read"),
            std::string::npos)
      << refusal(good);
  // The same pixels in a single-part file are read.
  EXPECT_EQ(refusal(scanLineFile(dir, 4, 40, Imf::ZIP_COMPRESSION)), "");
}
