#pragma once
// EXR through OpenEXR itself: every channel as float, string attributes as
// metadata, multithreaded (de)compression. See image_io.hpp for the rules.
#include <filesystem>
#include <span>
#include <string>

#include "image/image.hpp"

namespace ibl {

struct WriteOptions;

Image readExr(const std::filesystem::path& path);
// The same from a whole EXR file in memory (name is for messages), decoded on the calling thread.
Image readExrBytes(std::span<const char> bytes, const std::string& name);
// Writes to `path` as it is (the caller handles the atomic rename).
void writeExr(const std::filesystem::path& path, const Image& image, const WriteOptions& options,
              const std::string& displayName);

}  // namespace ibl
