#include "image/exr_scanline_decoder.hpp"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfLineOrder.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfVersion.h>
#include <libdeflate.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "core/large_page_allocator.hpp"
#include "core/parallel.hpp"

namespace ibl {

namespace {

static_assert(std::endian::native == std::endian::little, "EXR data is little-endian; the copies below assume so");

int linesPerChunk(Imf::Compression compression) {
  return compression == Imf::ZIP_COMPRESSION ? 16 : 1;  // ImfCompressor's numScanLines
}

// Where each channel of a scan line lies in a decoded chunk (channels in the
// file's order, OpenEXR's ChannelList: by name), and where it goes in the image.
struct FileChannel {
  Imf::PixelType type;
  int imageChannel;
  std::size_t offsetInLine;  // bytes from the start of the line
};

struct Layout {
  int minY = 0, width = 0, height = 0, channels = 0, lines = 1;
  std::size_t bytesPerLine = 0;
  Imf::Compression compression = Imf::NO_COMPRESSION;
  std::vector<FileChannel> fileChannels;
};

std::uint32_t le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
std::uint64_t le64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// OpenEXR's RLE (ImfRle.cpp): a negative count -n copies the next n bytes, a
// count n >= 0 repeats the next byte n + 1 times. True only when the input is
// used up exactly as it fills `out` exactly.
bool unRle(const unsigned char* in, std::size_t inBytes, unsigned char* out, std::size_t outBytes) {
  std::size_t i = 0, o = 0;
  while (i < inBytes) {
    const int count = static_cast<signed char>(in[i++]);
    if (count < 0) {
      const auto n = static_cast<std::size_t>(-count);
      if (n > inBytes - i || n > outBytes - o) return false;
      std::memcpy(out + o, in + i, n);
      i += n, o += n;
    } else {
      const auto n = static_cast<std::size_t>(count) + 1;
      if (i >= inBytes || n > outBytes - o) return false;
      std::memset(out + o, in[i], n);
      i += 1, o += n;
    }
  }
  return o == outBytes;
}

// The ZIP and RLE compressors' last two stages undone: each byte was stored as
// the difference to the previous one (+128), after splitting the data into its
// even and odd bytes (ImfZip.cpp, ImfRleCompressor.cpp).
void undoPredictorAndReorder(unsigned char* t, std::size_t n, unsigned char* out) {
  for (std::size_t k = 1; k < n; ++k) t[k] = static_cast<unsigned char>(t[k - 1] + t[k] - 128);
  const std::size_t half = (n + 1) / 2;
  const unsigned char* odd = t + half;
  for (std::size_t k = 0; k < n / 2; ++k) {
    out[2 * k] = t[k];
    out[2 * k + 1] = odd[k];
  }
  if (n % 2) out[n - 1] = t[n / 2];
}

// Lines of decoded chunk data (XDR: each line holds every channel's samples in
// turn) into the interleaved float image, from image row `row` on.
void convertLines(const Layout& layout, const unsigned char* data, int row, int lines, float* pixels) {
  const std::size_t w = static_cast<std::size_t>(layout.width), C = static_cast<std::size_t>(layout.channels);
  // OpenEXR converts half with Imath's table (libOpenEXR is built without F16C); so does this.
  const imath_half_uif_t* halfToFloat = imath_half_to_float_table;
  for (int l = 0; l < lines; ++l) {
    const unsigned char* line = data + static_cast<std::size_t>(l) * layout.bytesPerLine;
    float* dst = pixels + static_cast<std::size_t>(row + l) * w * C;
    for (const FileChannel& fc : layout.fileChannels) {
      const unsigned char* src = line + fc.offsetInLine;
      float* d = dst + fc.imageChannel;
      if (fc.type == Imf::FLOAT) {
        for (std::size_t x = 0; x < w; ++x) std::memcpy(d + x * C, src + 4 * x, 4);
      } else {
        for (std::size_t x = 0; x < w; ++x) {
          const unsigned bits = src[2 * x] | unsigned(src[2 * x + 1]) << 8;
          d[x * C] = halfToFloat[bits].f;
        }
      }
    }
  }
}

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

struct ScratchDeleter {
  std::size_t bytes;
  void operator()(unsigned char* p) const { large_pages::deallocate(p, bytes); }
};

// One worker's chunk decoding, with its own buffers.
class ChunkDecoder {
 public:
  ChunkDecoder(const Layout& layout, std::span<const char> file, unsigned char* scratch, std::size_t chunkBytes)
      : layout_(layout), file_(file), inflated_(scratch), reordered_(scratch + chunkBytes) {}

  // Chunk `index` at file offset `at` into the image; false to decline.
  bool decode(std::size_t index, std::uint64_t at, float* pixels) {
    const std::uint64_t size = file_.size();
    if (at > size || size - at < 8) return false;
    const char* header = file_.data() + at;
    const auto y = static_cast<std::int32_t>(le32(header));
    const auto dataSize = static_cast<std::int32_t>(le32(header + 4));
    const std::int64_t row = static_cast<std::int64_t>(index) * layout_.lines;
    if (std::int64_t(y) != std::int64_t(layout_.minY) + row) return false;
    if (dataSize <= 0 || static_cast<std::uint64_t>(dataSize) > size - at - 8) return false;
    const int lines = static_cast<int>(std::min<std::int64_t>(layout_.lines, layout_.height - row));
    const std::size_t expected = static_cast<std::size_t>(lines) * layout_.bytesPerLine;
    const auto* data = reinterpret_cast<const unsigned char*>(header + 8);
    const auto stored = static_cast<std::size_t>(dataSize);
    if (stored > expected) return false;
    // As OpenEXR: data no smaller than the lines is stored as it is, whatever the compression.
    if (stored == expected) {
      convertLines(layout_, data, static_cast<int>(row), lines, pixels);
      return true;
    }
    switch (layout_.compression) {
      case Imf::ZIP_COMPRESSION:
      case Imf::ZIPS_COMPRESSION:
        if (!inflater_) inflater_.reset(libdeflate_alloc_decompressor());
        if (!inflater_) return false;
        {
          // No actual-size pointer for the output: libdeflate then requires exactly `expected` bytes.
          // The stream must also use up the chunk exactly: libdeflate ignores bytes after it, where
          // OpenEXR can refuse the file (a data size that overlaps the next chunk, found by fuzzing).
          std::size_t consumed = 0;
          if (libdeflate_zlib_decompress_ex(inflater_.get(), data, stored, inflated_, expected, &consumed, nullptr) !=
                  LIBDEFLATE_SUCCESS ||
              consumed != stored)
            return false;
          break;
        }
      case Imf::RLE_COMPRESSION:
        if (!unRle(data, stored, inflated_, expected)) return false;
        break;
      default:
        return false;  // uncompressed data smaller than its lines
    }
    undoPredictorAndReorder(inflated_, expected, reordered_);
    convertLines(layout_, reordered_, static_cast<int>(row), lines, pixels);
    return true;
  }

 private:
  const Layout& layout_;
  std::span<const char> file_;
  unsigned char* inflated_;
  unsigned char* reordered_;
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> inflater_;
};

// True when every chunk starts where the one before it in the file's line order ends.
// OpenEXR reads chunks in that order and seeks by the offset table only for the
// first one: a file whose chunks leave gaps or overlap reads differently there
// (an error, found by fuzzing), so it is left to OpenEXR.
bool chunksFollowEachOther(std::span<const char> file, const char* table, std::size_t chunks, bool decreasing) {
  std::uint64_t expectedAt = 0;
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::size_t index = decreasing ? chunks - 1 - k : k;
    const std::uint64_t at = le64(table + 8 * index);
    if (at > file.size() || file.size() - at < 8) return false;
    if (k > 0 && at != expectedAt) return false;
    const auto dataSize = static_cast<std::int32_t>(le32(file.data() + at + 4));
    if (dataSize <= 0) return false;
    expectedAt = at + 8 + static_cast<std::uint64_t>(dataSize);
  }
  return true;
}

}  // namespace

bool exrScanlinesDecodable(const Imf::Header& header, int fileVersion) {
  if (Imf::isTiled(fileVersion) || Imf::isNonImage(fileVersion) || Imf::isMultiPart(fileVersion)) return false;
  if (header.hasType() && header.type() != Imf::SCANLINEIMAGE) return false;
  const Imf::Compression c = header.compression();
  if (c != Imf::NO_COMPRESSION && c != Imf::RLE_COMPRESSION && c != Imf::ZIPS_COMPRESSION && c != Imf::ZIP_COMPRESSION)
    return false;
  int count = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it, ++count) {
    const Imf::Channel& ch = it.channel();
    if ((ch.type != Imf::HALF && ch.type != Imf::FLOAT) || ch.xSampling != 1 || ch.ySampling != 1) return false;
  }
  return count > 0;
}

bool decodeExrScanlines(std::span<const char> file, const Imf::Header& header, std::uint64_t tableOffset, Image& image,
                        int threads) {
  Layout layout;
  const Imath::Box2i window = header.dataWindow();
  layout.minY = window.min.y;
  layout.width = image.width, layout.height = image.height, layout.channels = image.channels;
  layout.compression = header.compression();
  layout.lines = linesPerChunk(layout.compression);
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const auto named = std::find(image.channelNames.begin(), image.channelNames.end(), it.name());
    if (named == image.channelNames.end()) return false;
    const Imf::PixelType type = it.channel().type;
    layout.fileChannels.push_back({type, static_cast<int>(named - image.channelNames.begin()), layout.bytesPerLine});
    layout.bytesPerLine += static_cast<std::size_t>(layout.width) * (type == Imf::HALF ? 2 : 4);
  }
  if (static_cast<int>(layout.fileChannels.size()) != image.channels) return false;
  const std::size_t chunkBytes = layout.bytesPerLine * static_cast<std::size_t>(layout.lines);
  if (chunkBytes > static_cast<std::size_t>(std::numeric_limits<int>::max())) return false;  // OpenEXR's int sizes
  const std::size_t chunks = (static_cast<std::size_t>(layout.height) + layout.lines - 1) / layout.lines;
  if (tableOffset > file.size() || (file.size() - tableOffset) / 8 < chunks) return false;
  const char* table = file.data() + tableOffset;
  if (!chunksFollowEachOther(file, table, chunks, header.lineOrder() == Imf::DECREASING_Y)) return false;

  const std::size_t workers = std::min<std::size_t>(chunks, static_cast<std::size_t>(resolveThreadCount(threads)));
  // Every worker's two buffers in one allocation, at least large_pages' threshold so that it
  // gets huge pages: small pages cost a hypervisor trip each here (core/large_page_allocator).
  const std::size_t scratchBytes = std::max(2 * chunkBytes * workers, large_pages::kThreshold);
  const std::unique_ptr<unsigned char, ScratchDeleter> scratch(
      static_cast<unsigned char*>(large_pages::allocate(scratchBytes)), ScratchDeleter{scratchBytes});
  std::atomic<std::size_t> next{0};
  std::atomic<bool> declined{false};
  float* pixels = image.pixels.data();
  parallelFor(workers, static_cast<int>(workers), [&](std::size_t first, std::size_t last) {
    for (std::size_t worker = first; worker < last; ++worker) {
      ChunkDecoder decoder(layout, file, scratch.get() + 2 * chunkBytes * worker, chunkBytes);
      for (std::size_t chunk; !declined.load(std::memory_order_relaxed) && (chunk = next++) < chunks;)
        if (!decoder.decode(chunk, le64(table + 8 * chunk), pixels)) declined = true;
    }
  });
  return !declined;
}

}  // namespace ibl
