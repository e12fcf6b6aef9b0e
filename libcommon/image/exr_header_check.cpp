#include "image/exr_header_check.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"

namespace ibl {

namespace {

struct CompressionFacts {
  const char* name;
  std::int64_t linesPerChunk;  // scan lines per chunk (ImfCompressor's numScanLines)
  std::uint64_t maxExpansion;  // decoded bytes per stored byte, at most
};

// Upper bounds, from how each method stores data: RLE a run of at most 128 bytes
// in 2; deflate at most 1032 to 1 (258-byte matches in 2 bits); PIZ's Huffman runs
// at most 512 bytes in 10 bits, below deflate's bound; PXR24 deflates floats cut to
// 3 bytes (1032 x 4/3); B44A a flat 4x4 half block (32 bytes) in 3; DWA runs
// 64-to-1 stages (a DCT block's DC and end-of-block code, RLE) into deflate, 64 x 1032,
// doubled for headroom since its stages are the least simple to bound.
constexpr CompressionFacts kCompressions[] = {
    {"none", 1, 1},      {"rle", 1, 64},  {"zips", 1, 1032}, {"zip", 16, 1032},           {"piz", 32, 1032},
    {"pxr24", 16, 1376}, {"b44", 32, 12}, {"b44a", 32, 12},  {"dwaa", 32, 2 * 64 * 1032}, {"dwab", 256, 2 * 64 * 1032}};
constexpr int kCompressionCount = static_cast<int>(std::size(kCompressions));

// A tile or chunk buffer this small is allowed whatever the file size: a tiled
// file smaller than one tile is legitimate (a 10 x 10 image in 64 x 64 tiles).
constexpr std::uint64_t kBufferAllowance = 1 << 20;

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mulSat(std::uint64_t a, std::uint64_t b) {
  return a != 0 && b > kMax / a ? kMax : a * b;
}
std::uint64_t addSat(std::uint64_t a, std::uint64_t b) {
  return b > kMax - a ? kMax : a + b;
}

int roundLog2(std::int64_t x, int roundingMode) {
  int y = 0, r = 0;
  for (; x > 1; x >>= 1, ++y) r |= static_cast<int>(x & 1);
  return roundingMode == 1 ? y + r : y;
}

std::int64_t levelSize(std::int64_t size, int level, int roundingMode) {
  const std::int64_t b = std::int64_t(1) << level;
  std::int64_t s = size / b;
  if (roundingMode == 1 && s * b < size) ++s;
  return std::max<std::int64_t>(s, 1);
}

std::int64_t widthOf(const ExrBox& b) {
  return std::int64_t(b.maxX) - b.minX + 1;
}
std::int64_t heightOf(const ExrBox& b) {
  return std::int64_t(b.maxY) - b.minY + 1;
}

std::uint64_t pixelTypeBytes(std::int32_t type) {
  return type == 1 ? 2 : 4;
}

// Bytes of one part's decoded pixels (level 0) and of one of its pixels (full-resolution channels).
std::uint64_t decodedBytes(const ExrPartHeader& part) {
  std::uint64_t bytes = 0;
  for (const auto& [channel, c] : part.channels)
    bytes = addSat(bytes, mulSat(mulSat(static_cast<std::uint64_t>(widthOf(part.dataWindow) / c.xSampling),
                                        static_cast<std::uint64_t>(heightOf(part.dataWindow) / c.ySampling)),
                                 pixelTypeBytes(c.type)));
  return bytes;
}

std::uint64_t bytesPerPixel(const ExrPartHeader& part) {
  std::uint64_t bytes = 0;
  for (const auto& [channel, c] : part.channels) bytes += pixelTypeBytes(c.type);
  return bytes;
}

std::string times(std::uint64_t a, std::uint64_t b) {
  return std::to_string(a) + " x " + std::to_string(b);
}

}  // namespace

std::uint64_t exrChunkCount(const ExrPartHeader& part, bool tiled) {
  const std::int64_t w = widthOf(part.dataWindow), h = heightOf(part.dataWindow);
  if (!tiled) {
    const std::int64_t lines = kCompressions[std::clamp(part.compression, 0, kCompressionCount - 1)].linesPerChunk;
    return static_cast<std::uint64_t>((h + lines - 1) / lines);
  }
  // As ImfTiledMisc counts them: levels from the data window, tiles per level rounded up.
  const ExrTileDescription& t = *part.tiles;
  const int rounding = t.roundingMode;
  const int xLevels = t.levelMode == 0 ? 1 : roundLog2(t.levelMode == 1 ? std::max(w, h) : w, rounding) + 1;
  const int yLevels = t.levelMode == 0 ? 1 : roundLog2(t.levelMode == 1 ? std::max(w, h) : h, rounding) + 1;
  const auto tilesAcross = [&](std::int64_t size, int level, std::uint32_t tile) {
    return static_cast<std::uint64_t>((levelSize(size, level, rounding) + tile - 1) / tile);
  };
  std::uint64_t chunks = 0;
  if (t.levelMode == 2) {
    std::uint64_t xs = 0, ys = 0;
    for (int l = 0; l < xLevels; ++l) xs += tilesAcross(w, l, t.xSize);
    for (int l = 0; l < yLevels; ++l) ys += tilesAcross(h, l, t.ySize);
    chunks = mulSat(xs, ys);
  } else {
    for (int l = 0; l < xLevels; ++l)
      chunks = addSat(chunks, mulSat(tilesAcross(w, l, t.xSize), tilesAcross(h, l, t.ySize)));
  }
  return chunks;
}

void checkExrAllocations(const ExrHeaders& headers, std::uint64_t fileBytes, const std::string& name) {
  const bool multipart = (headers.version & kExrMultipartFlag) != 0;
  const auto fail = [&](std::size_t index, const std::string& what) {
    throw ToolError(name, "cannot read EXR: " + (multipart ? "part " + std::to_string(index) + ": " : "") + what);
  };
  if (headers.parts.empty()) fail(0, "a multi-part file with no parts");
  const std::uint64_t payload = fileBytes > headers.end ? fileBytes - headers.end : 0;
  std::uint64_t offsetBytes = 0;
  for (std::size_t index = 0; index < headers.parts.size(); ++index) {
    const ExrPartHeader& part = headers.parts[index];
    const std::string type = part.type.value_or("");
    if ((!multipart && (headers.version & kExrNonImageFlag)) || type == "deepscanline" || type == "deeptile")
      fail(index, "deep data is not supported");
    bool tiled;
    if (multipart) {
      if (type != "scanlineimage" && type != "tiledimage")
        fail(index, part.type ? "unknown part type '" + type + "'" : "no 'type' attribute");
      tiled = type == "tiledimage";
    } else {
      tiled = (headers.version & kExrTiledFlag) != 0;
      if (part.type && ((type != "scanlineimage" && type != "tiledimage") || (type == "tiledimage") != tiled))
        fail(index, "the 'type' attribute '" + type + "' contradicts the version field (" +
                        (tiled ? "tiled" : "scan lines") + ")");
    }
    if (part.compression < 0 || part.compression >= kCompressionCount)
      fail(index, "unknown compression method " + std::to_string(part.compression));
    const CompressionFacts& compression = kCompressions[part.compression];
    const std::int64_t w = widthOf(part.dataWindow), h = heightOf(part.dataWindow);
    if (w <= 0 || h <= 0 || w > std::numeric_limits<int>::max() || h > std::numeric_limits<int>::max())
      fail(index, "invalid data window (" + std::to_string(w) + " x " + std::to_string(h) + " pixels)");
    for (const auto& [channel, c] : part.channels) {
      if (c.type < 0 || c.type > 2)
        fail(index, "channel '" + c.name + "' has unknown pixel type " + std::to_string(c.type));
      if (c.xSampling < 1 || c.ySampling < 1 || w % c.xSampling != 0 || h % c.ySampling != 0)
        fail(index, "channel '" + c.name + "' has invalid sampling " + std::to_string(c.xSampling) + " x " +
                        std::to_string(c.ySampling));
      // The part readExr reads takes every channel at full resolution (its frame buffer has no subsampling).
      if (index == 0 && (c.xSampling != 1 || c.ySampling != 1))
        fail(index, "channel '" + c.name + "' is subsampled (" + std::to_string(c.xSampling) + " x " +
                        std::to_string(c.ySampling) + "); subsampled channels are not supported");
    }
    if (tiled) {
      if (!part.tiles) fail(index, "a tiled image with no 'tiles' attribute");
      const ExrTileDescription& t = *part.tiles;
      if (t.xSize < 1 || t.ySize < 1 || t.xSize > std::numeric_limits<int>::max() ||
          t.ySize > std::numeric_limits<int>::max())
        fail(index, "invalid tile size " + times(t.xSize, t.ySize));
      if (t.levelMode > 2 || t.roundingMode > 1)
        fail(index, "invalid tile level mode " + std::to_string(t.levelMode) + " or rounding mode " +
                        std::to_string(t.roundingMode));
    }
    const std::uint64_t chunks = exrChunkCount(part, tiled);
    if (part.chunkCount && (*part.chunkCount < 0 || static_cast<std::uint64_t>(*part.chunkCount) != chunks))
      fail(index, "the 'chunkCount' attribute says " + std::to_string(*part.chunkCount) + " chunks, the layout has " +
                      std::to_string(chunks));
    offsetBytes = addSat(offsetBytes, mulSat(chunks, 8));
    if (offsetBytes > payload)
      fail(
          index,
          std::to_string(chunks) + " chunks (" + times(w, h) + " pixels, " +
              (tiled ? "in " + times(part.tiles->xSize, part.tiles->ySize) + " tiles" : std::string(compression.name)) +
              ") need more 8-byte offsets than the " + std::to_string(payload) + " bytes after the header hold");
    const std::uint64_t canHold = mulSat(payload, compression.maxExpansion);
    const std::uint64_t decoded = decodedBytes(part);
    if (decoded > canHold)
      fail(index, times(w, h) + " pixels of " + std::to_string(part.channels.size()) + " channels are " +
                      std::to_string(decoded) + " bytes decoded, more than '" + compression.name +
                      "' compression (at most " + std::to_string(compression.maxExpansion) +
                      " to 1) can store in the " + std::to_string(payload) + " bytes after the header");
    // A tile buffer can be any size, apart from the image's (a scan-line chunk
    // buffer holds at most 256 of its lines, so the decoded bound covers it).
    if (tiled) {
      const std::uint64_t tile = mulSat(mulSat(part.tiles->xSize, part.tiles->ySize), bytesPerPixel(part));
      if (tile > std::max(canHold, kBufferAllowance))
        fail(index, "a tile of " + times(part.tiles->xSize, part.tiles->ySize) + " pixels is " + std::to_string(tile) +
                        " bytes decoded, more than the file can store");
    }
  }
}

void checkExrChunkTable(Imf::IStream& in, const ExrHeaders& headers, std::uint64_t fileBytes, const std::string& name) {
  if ((headers.version & kExrMultipartFlag) || headers.parts.size() != 1) return;
  const ExrPartHeader& part = headers.parts[0];
  const bool tiled = (headers.version & kExrTiledFlag) != 0;
  const std::uint64_t chunks = exrChunkCount(part, tiled);  // checkExrAllocations: 8 x chunks fit the file
  const std::uint64_t firstChunk = headers.end + 8 * chunks;
  const std::uint64_t chunkHeader = tiled ? 20 : 8;  // tile x, y, level x, y, or scan line y; then the data size
  const auto read = [&](std::uint64_t at, int bytes) {
    unsigned char b[8] = {};
    in.seekg(at);
    in.read(reinterpret_cast<char*>(b), bytes);
    std::uint64_t v = 0;
    for (int k = bytes - 1; k >= 0; --k) v = v << 8 | b[k];
    return v;
  };
  for (std::uint64_t i = 0; i < chunks; ++i) {
    const auto fail = [&](const std::string& what) {
      throw ToolError(name,
                      "cannot read EXR: chunk " + std::to_string(i) + " of " + std::to_string(chunks) + " " + what);
    };
    const std::uint64_t at = read(headers.end + 8 * i, 8);
    if (at == 0) fail("is missing (offset 0: an incomplete file)");
    if (at < firstChunk || at > fileBytes || chunkHeader > fileBytes - at)
      fail("is at offset " + std::to_string(at) + ", outside the file's " + std::to_string(fileBytes) + " bytes");
    const auto size = static_cast<std::int32_t>(read(at + chunkHeader - 4, 4));
    if (size <= 0 || static_cast<std::uint64_t>(size) > fileBytes - at - chunkHeader)
      fail("has a data size of " + std::to_string(size) + " bytes, " +
           (size <= 0 ? std::string("not a chunk") : "past the end of the file"));
  }
  in.seekg(0);
}

void checkExrHeader(Imf::IStream& in, std::uint64_t fileBytes, const std::string& name) {
  if (const std::optional<ExrHeaders> headers = walkExrHeaders(in, fileBytes, name)) {
    // OpenEXR 3.1 decodes a zero-size chunk of a multi-part file from a stale buffer
    // too, and checkExrChunkTable reads the single-part layout only; no tool needs parts.
    if (headers->version & kExrMultipartFlag)
      throw ToolError(name, "cannot read EXR: a multi-part file (" + std::to_string(headers->parts.size()) +
                                " parts); only single-part EXR files are read");
    checkExrAllocations(*headers, fileBytes, name);
    checkExrChunkTable(in, *headers, fileBytes, name);
  }
}

}  // namespace ibl
