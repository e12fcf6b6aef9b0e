#pragma once
// Reading and writing images: EXR through OpenEXR (fast start-up), every other
// format (Radiance HDR, PFM, PNG, TIFF...) through the OpenImageIO plug-in.
// Reads always give float pixels with row 0 at the top. Writes are atomic.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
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

// Throws ToolError(path, ...) for a missing or unreadable file, one that is not a
// regular file (core/input_file), a header whose size is above limits::kInputPixels or
// more than the file's bytes can hold (before any pixel is allocated), and when memory runs out.
Image readImage(const std::filesystem::path& path);

// The size check readImage applies to a non-EXR header (format: OpenImageIO's name, "hdr", "pfm"...):
// an error message, or empty (also an out-of-memory one when the address-space limit leaves no
// room to decode it, core/address_space). Throws the limit's usage error above limits::kInputPixels.
std::string imageSizeProblem(long long width, long long height, int channels, std::uint64_t fileBytes,
                             const std::string& format, const std::string& name);

// Writes every metadata entry as a string attribute. The format comes from the
// extension; 8-bit formats (PNG) take values already in [0,1] and quantise them.
void writeImage(const std::filesystem::path& path, const Image& image, const WriteOptions& options = {});

class AtomicOutput;
// Writes the image to out's temporary (format from the target's extension) without
// committing it, so several files can be written first and then committed together.
void writeImageUncommitted(const AtomicOutput& out, const Image& image, const WriteOptions& options = {});

// Writes every file to its temporary, then renames them all: a failure leaves none of them.
void writeImagesTogether(const std::vector<std::pair<std::filesystem::path, const Image*>>& files,
                         const WriteOptions& options = {});

}  // namespace ibl
