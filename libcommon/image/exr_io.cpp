#include "image/exr_io.hpp"

#include <Imath/half.h>
#include <OpenEXR/IexBaseExc.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVersion.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <vector>

#include "core/backed_memory.hpp"
#include "core/checked_file.hpp"
#include "core/error.hpp"
#include "core/mapped_file.hpp"
#include "core/parallel.hpp"
#include "core/text.hpp"
#include "image/exr_header_check.hpp"
#include "image/exr_scanline_decoder.hpp"
#include "image/image_io.hpp"

namespace ibl {

namespace {

// OpenEXR's own file stream cannot report a failed write of the offset table,
// which its OutputFile writes in a destructor that swallows errors: this one
// writes through CheckedFile, whose finish() reports the first failure.
class CheckedExrStream : public Imf::OStream {
 public:
  CheckedExrStream(CheckedFile& file, const std::string& name) : Imf::OStream(name.c_str()), file_(file) {}
  void write(const char c[], int n) override { file_.write(c, static_cast<std::size_t>(n)); }
  uint64_t tellp() override { return file_.tell(); }
  void seekp(uint64_t pos) override { file_.seek(pos); }

 private:
  CheckedFile& file_;
};

void useEveryCore() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(resolveThreadCount(0)); });
}

// R, G, B, A first in that order (OpenEXR lists channels alphabetically), then the rest.
int channelRank(const std::string& name) {
  static const char* order[] = {"R", "G", "B", "A"};
  for (int k = 0; k < 4; ++k)
    if (name == order[k]) return k;
  return 4;
}

Imf::Compression compressionOf(const std::string& name, const std::string& file) {
  if (name == "none") return Imf::NO_COMPRESSION;
  if (name == "zip") return Imf::ZIP_COMPRESSION;
  if (name == "zips") return Imf::ZIPS_COMPRESSION;
  if (name == "piz") return Imf::PIZ_COMPRESSION;
  if (name == "rle") return Imf::RLE_COMPRESSION;
  throw ToolError(file, "unknown EXR compression '" + name + "'", kExitUsage);
}

Imf::FrameBuffer frameBufferFor(const Image& image, const Imath::Box2i& window) {
  Imf::FrameBuffer fb;
  const std::size_t xStride = sizeof(float) * image.channels, yStride = xStride * image.width;
  // OpenEXR addresses pixel (x, y) of the data window at base + x xStride + y yStride.
  char* origin = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data())) -
                 static_cast<std::ptrdiff_t>(window.min.x * xStride + window.min.y * yStride);
  for (int c = 0; c < image.channels; ++c)
    fb.insert(image.channelNames[c], Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), xStride, yStride));
  return fb;
}

// An EXR file already in memory, for Imf::InputFile.
class MemoryStream final : public Imf::IStream {
 public:
  MemoryStream(std::span<const char> bytes, const std::string& name) : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || pos_ > bytes_.size() || static_cast<std::size_t>(n) > bytes_.size() - pos_)
      throw IEX_NAMESPACE::InputExc("unexpected end of file");
    if (n > 0) std::memcpy(c, bytes_.data() + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return pos_ < bytes_.size();
  }
  std::uint64_t tellg() override { return pos_; }
  void seekg(std::uint64_t pos) override { pos_ = pos; }  // read() refuses a position past the end

 private:
  std::span<const char> bytes_;
  std::uint64_t pos_ = 0;
};

// The image a header describes: channels R, G, B, A first, string attributes as
// metadata, zeroed pixels whose fresh pages `threads` threads back at once.
Image imageFor(const Imf::Header& header, const std::string& name, int threads) {
  const Imath::Box2i window = header.dataWindow();
  // In 64 bits: a window from INT_MIN to INT_MAX is representable in the header, not its width in an int.
  const std::int64_t w64 = std::int64_t(window.max.x) - window.min.x + 1,
                     h64 = std::int64_t(window.max.y) - window.min.y + 1;
  std::vector<std::string> names;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) names.push_back(it.name());
  if (w64 <= 0 || h64 <= 0 || names.empty()) throw ToolError(name, "image has no pixels");
  if (w64 > std::numeric_limits<int>::max() || h64 > std::numeric_limits<int>::max())
    throw ToolError(name, "image is " + std::to_string(w64) + "x" + std::to_string(h64) + ", too large");
  const int w = static_cast<int>(w64), h = static_cast<int>(h64);
  std::stable_sort(names.begin(), names.end(),
                   [](const std::string& a, const std::string& b) { return channelRank(a) < channelRank(b); });
  Image image;
  image.width = w, image.height = h, image.channels = static_cast<int>(names.size());
  image.channelNames = names;
  assignZeroBacked(image.pixels, static_cast<std::size_t>(w) * h * image.channels, threads);
  for (auto it = header.begin(); it != header.end(); ++it)
    if (std::strcmp(it.attribute().typeName(), "string") == 0)
      image.metadata[it.name()] = static_cast<const Imf::StringAttribute&>(it.attribute()).value();
  return image;
}

Image readOpened(Imf::InputFile& file, const std::string& name, int threads) {
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  Image image = imageFor(header, name, threads);
  file.setFrameBuffer(frameBufferFor(image, window));
  file.readPixels(window.min.y, window.max.y);
  return image;
}

// The file through exr_scanline_decoder, where that decodes it; nullopt otherwise.
// The header is OpenEXR's own (Imf::Header::readFrom and sanityCheck, as
// Imf::InputFile reads it); whatever OpenEXR would object to is declined, for
// Imf::InputFile to say so.
std::optional<Image> readScanlinesFast(std::span<const char> bytes, const std::string& name, int threads) {
  MemoryStream stream(bytes, name);
  Imf::Header header;
  int version = 0;
  try {
    char start[8];
    stream.read(start, 8);
    std::memcpy(&version, start + 4, 4);
    if (!Imf::isImfMagic(start) || Imf::getVersion(version) != Imf::EXR_VERSION ||
        !Imf::supportsFlags(Imf::getFlags(version)))
      return std::nullopt;
    header.readFrom(stream, version);
    header.sanityCheck(Imf::isTiled(version));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!exrScanlinesDecodable(header, version)) return std::nullopt;
  Image image = imageFor(header, name, threads);
  if (!decodeExrScanlines(bytes, header, stream.tellg(), image, threads)) return std::nullopt;
  return image;
}

// A whole EXR file in memory: the fast decoder, else OpenEXR's reader with
// `imfThreads` worker threads.
Image readExrFrom(std::span<const char> bytes, const std::string& name, int threads, int imfThreads) {
  try {
    {
      MemoryStream stream(bytes, name);
      checkExrHeader(stream, bytes.size(), name);
    }
    if (std::optional<Image> image = readScanlinesFast(bytes, name, threads)) return std::move(*image);
    MemoryStream stream(bytes, name);
    Imf::InputFile file(stream, imfThreads);
    return readOpened(file, name, threads);
  } catch (const ToolError&) {
    throw;
  } catch (const std::exception& e) {
    throw ToolError(name, "cannot read EXR: " + libraryMessage(e));
  }
}

}  // namespace

Image readExr(const std::filesystem::path& path) {
  useEveryCore();
  const MappedFile file(path.string(), "cannot read EXR");
  return readExrFrom(file.bytes(), path.string(), 0, Imf::globalThreadCount());
}

Image readExrBytes(std::span<const char> bytes, const std::string& name) {
  return readExrFrom(bytes, name, 1, 0);  // 0: no OpenEXR worker threads
}

std::optional<Image> readExrBytesFast(std::span<const char> bytes, const std::string& name, int threads) {
  try {
    {
      MemoryStream stream(bytes, name);
      checkExrHeader(stream, bytes.size(), name);
    }
    return readScanlinesFast(bytes, name, threads);
  } catch (const ToolError&) {
    throw;
  } catch (const std::exception& e) {
    throw ToolError(name, "cannot read EXR: " + libraryMessage(e));
  }
}

Image readExrBytesWithOpenExr(std::span<const char> bytes, const std::string& name) {
  try {
    {
      MemoryStream stream(bytes, name);
      checkExrHeader(stream, bytes.size(), name);
    }
    MemoryStream stream(bytes, name);
    Imf::InputFile file(stream, 0);
    return readOpened(file, name, 1);
  } catch (const ToolError&) {
    throw;
  } catch (const std::exception& e) {
    throw ToolError(name, "cannot read EXR: " + libraryMessage(e));
  }
}

void writeExr(const std::filesystem::path& path, const Image& image, const WriteOptions& options,
              const std::string& displayName) {
  useEveryCore();
  Imf::Header header(image.width, image.height);
  header.compression() = compressionOf(options.compression, displayName);
  const std::vector<std::string> names = image.channelNames.size() == static_cast<std::size_t>(image.channels)
                                             ? image.channelNames
                                             : defaultChannelNames(image.channels);
  for (const auto& name : names) header.channels().insert(name, Imf::Channel(options.half ? Imf::HALF : Imf::FLOAT));
  for (const auto& [key, value] : image.metadata) header.insert(key, Imf::StringAttribute(value));
  // OpenEXR's writer does not convert: half channels take a half frame buffer. A
  // finite value beyond half's range would become Inf, so it is refused instead.
  std::vector<half> halves;
  if (options.half) {
    halves.resize(image.pixels.size());
    for (std::size_t k = 0; k < image.pixels.size(); ++k) {
      const float v = image.pixels[k];
      if (std::isfinite(v) && std::abs(v) > static_cast<float>(HALF_MAX))
        throw ToolError(displayName, "--half: value " + std::to_string(v) + " exceeds half's range (" +
                                         std::to_string(static_cast<float>(HALF_MAX)) + "); write float32");
      halves[k] = half(v);
    }
  }
  CheckedFile out(path, displayName, "EXR");
  try {
    CheckedExrStream stream(out, displayName);
    Imf::OutputFile file(stream, header);
    Imf::FrameBuffer fb;
    const std::size_t elem = options.half ? sizeof(half) : sizeof(float);
    const std::size_t xStride = elem * image.channels, yStride = xStride * image.width;
    char* base = options.half ? reinterpret_cast<char*>(halves.data())
                              : reinterpret_cast<char*>(const_cast<float*>(image.pixels.data()));
    for (int c = 0; c < image.channels; ++c)
      fb.insert(names[c], Imf::Slice(options.half ? Imf::HALF : Imf::FLOAT, base + c * elem, xStride, yStride));
    file.setFrameBuffer(fb);
    file.writePixels(image.height);
  } catch (const ToolError&) {
    throw;
  } catch (const std::exception& e) {
    throw ToolError(displayName, "cannot write EXR: " + libraryMessage(e));
  }
  out.finish();  // the offset table, written as `file` closed, included
}

}  // namespace ibl
