#pragma once
// EXR through OpenEXR: every channel as float, string attributes as metadata,
// multithreaded (de)compression. Scan-line files in the usual compressions are
// decoded by image/exr_scanline_decoder (faster, the same pixels), the rest by
// Imf::InputFile; headers are always OpenEXR's. See image_io.hpp for the rules.
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "image/image.hpp"

namespace ibl {

struct WriteOptions;

Image readExr(const std::filesystem::path& path);
// The same from a whole EXR file in memory (name is for messages), decoded on the calling thread.
Image readExrBytes(std::span<const char> bytes, const std::string& name);
// The same through Imf::InputFile alone, never image/exr_scanline_decoder: the
// reference that tests and the fuzz harness hold the fast decoder to.
Image readExrBytesWithOpenExr(std::span<const char> bytes, const std::string& name);
// The fast decoder alone (after the same header checks): nullopt where it declines.
std::optional<Image> readExrBytesFast(std::span<const char> bytes, const std::string& name, int threads);
// Writes to `path` as it is (the caller handles the atomic rename).
void writeExr(const std::filesystem::path& path, const Image& image, const WriteOptions& options,
              const std::string& displayName);

}  // namespace ibl
