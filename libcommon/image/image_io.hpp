#pragma once
// Reading and writing images through OpenImageIO: EXR, Radiance HDR, PFM, PNG...
// Reads always give float pixels with row 0 at the top. Writes are atomic.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl {

struct WriteOptions {
  bool half = false;                // EXR: half floats instead of float32
  std::string compression = "zip";  // EXR compression: none, zip, zips, piz, rle (all lossless)
};

// The lossless EXR compressions offered on command lines.
const std::vector<std::string>& losslessExrCompressions();

// Throws ToolError(path, ...) for a missing or unreadable file.
Image readImage(const std::filesystem::path& path);

// Writes every metadata entry as a string attribute. The format comes from the
// extension; 8-bit formats (PNG) take values already in [0,1] and quantise them.
void writeImage(const std::filesystem::path& path, const Image& image, const WriteOptions& options = {});

}  // namespace ibl
