#pragma once
// An EXR file's headers read the way OpenEXR 3.1 reads them (Imf::Header::readFrom),
// before OpenEXR does: OpenEXR sizes buffers from what a header says (a string's
// declared size, a preview's width x height, a chunk count, a data window), and it
// reads most attribute types by their content or their type's own size, not by the
// declared size. A walk that stepped by declared sizes could lose step with
// OpenEXR's and stop checking what OpenEXR then allocates; this one consumes
// exactly what OpenEXR consumes, and refuses an attribute whose declared size
// disagrees with its content (OpenEXR's writer never writes one), so the two
// cannot part ways. tests/unit/exr_header_check_test compares the two walks
// position by position for every attribute type.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <OpenEXR/ImfIO.h>

namespace ibl {

// The version field's flags (OpenEXR's ImfVersion.h).
inline constexpr std::uint32_t kExrTiledFlag = 0x200, kExrNonImageFlag = 0x800, kExrMultipartFlag = 0x1000;

struct ExrChannelEntry {
  std::string name;
  std::int32_t type = 0;  // 0 uint, 1 half, 2 float
  std::int32_t xSampling = 1, ySampling = 1;
};

struct ExrBox {
  std::int32_t minX = 0, minY = 0, maxX = 0, maxY = 0;
};

struct ExrTileDescription {
  std::uint32_t xSize = 0, ySize = 0;
  int levelMode = 0, roundingMode = 0;  // ONE_LEVEL, MIPMAP, RIPMAP; ROUND_DOWN, ROUND_UP
};

// What one header says about the allocations that follow; OpenEXR's defaults
// (Imf::Header()) where an attribute is absent, the last value where it repeats.
struct ExrPartHeader {
  std::map<std::string, ExrChannelEntry> channels;  // by name, as Imf::ChannelList; a repeated name replaces
  ExrBox dataWindow{0, 0, 63, 63};
  int compression = 3;  // ZIP
  std::optional<ExrTileDescription> tiles;
  std::optional<std::string> type;  // "scanlineimage", "tiledimage", "deepscanline", "deeptile"
  std::optional<std::int32_t> chunkCount;
};

struct ExrHeaders {
  std::uint32_t version = 0;  // the version field: format version and flags
  std::vector<ExrPartHeader> parts;
  std::uint64_t end = 0;  // the offset just after the last header (where the offset tables start)
};

// Reads from the stream's start; nullopt (stream back at 0) when the file is not
// an EXR file, for OpenEXR to say so in its own words. Throws ToolError(name, ...)
// for a header that OpenEXR would read past the file's end (fileBytes in all)
// or allocate for beyond it, or whose declared sizes disagree with its content.
std::optional<ExrHeaders> walkExrHeaders(Imf::IStream& in, std::uint64_t fileBytes, const std::string& name);

}  // namespace ibl
