#pragma once
// Reading and writing images: EXR through OpenEXR (fast start-up), every other
// format (Radiance HDR, PFM, PNG, TIFF...) through the OpenImageIO plug-in.
// Reads always give float pixels with row 0 at the top. Writes are atomic.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl {

inline constexpr const char* kDefaultExrCompression = "rle";

struct WriteOptions {
  bool half = false;  // EXR: half floats instead of float32
  // EXR compression, lossless: none, zip, zips, piz, rle. Default rle: float HDR
  // pixels barely deflate (zip saves ~6% on Blender's HDRIs, at ~5x the write
  // time), while rle still packs black regions and costs almost nothing.
  std::string compression = kDefaultExrCompression;
};

// The lossless EXR compressions offered on command lines.
const std::vector<std::string>& losslessExrCompressions();

// Throws ToolError(path, ...) for a missing or unreadable file.
Image readImage(const std::filesystem::path& path);

// Writes every metadata entry as a string attribute. The format comes from the
// extension; 8-bit formats (PNG) take values already in [0,1] and quantise them.
void writeImage(const std::filesystem::path& path, const Image& image, const WriteOptions& options = {});

class AtomicOutput;
// Writes the image to out's temporary (format from the target's extension) without
// committing it, so several files can be written first and then committed together.
void writeImageUncommitted(const AtomicOutput& out, const Image& image, const WriteOptions& options = {});

}  // namespace ibl
