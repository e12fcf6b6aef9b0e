#pragma once
// What OpenEXR 3.1 and readExr allocate for a file, bounded by what the file can
// hold, before either allocates: OpenEXR sizes its offset tables by the chunk
// count (from the data window, the tiles and the compression, or a chunkCount
// attribute), its line and tile buffers by the data window and tile size, and
// readExr its float image by the data window and channels. A file cannot justify
// more decoded bytes than its compression can expand what follows the headers
// into (deflate at most 1032 to 1, and so on: maxExpansion), nor more chunks than
// it holds 8-byte offsets for. The headers are read by exr_header_walk, the way
// OpenEXR reads them.
#include <cstdint>
#include <string>

#include <OpenEXR/ImfIO.h>

#include "image/exr_header_walk.hpp"

namespace ibl {

// Reads from the stream's start and leaves it there; throws ToolError naming `name`
// ("cannot read EXR: ...") for a header OpenEXR would read or allocate beyond the
// file for (fileBytes in all), and for a multi-part file (OpenEXR would decode a
// chunk of size 0 there from a stale buffer), and lets OpenEXR refuse a file that is not EXR.
void checkExrHeader(Imf::IStream& stream, std::uint64_t fileBytes, const std::string& name);

// The chunk table of a single-part file, after the headers: every chunk present
// (an offset of 0 marks an incomplete file, which OpenEXR would patch up by
// scanning), inside the file, with a positive data size that fits. OpenEXR 3.1
// decodes a chunk of data size 0 from a stale buffer: pixels no file holds.
void checkExrChunkTable(Imf::IStream& stream, const ExrHeaders& headers, std::uint64_t fileBytes,
                        const std::string& name);

// The bounds alone, on headers already walked.
void checkExrAllocations(const ExrHeaders& headers, std::uint64_t fileBytes, const std::string& name);

// The number of chunks (scan-line blocks or tiles over every level) OpenEXR counts for a part.
std::uint64_t exrChunkCount(const ExrPartHeader& part, bool tiled);

}  // namespace ibl
