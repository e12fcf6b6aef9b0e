#pragma once
// The interface of the OpenImageIO plug-in (libcommon/oiio_plugin/). Linking
// OpenImageIO costs every process about 0.6 s at start-up here (Debian's build
// pulls in some 250 shared libraries), more than a whole cube conversion; so
// EXR, the format the tools exchange, is read and written with OpenEXR
// directly, and the plug-in is loaded with dlopen only for other formats
// (Radiance HDR, PFM, PNG, TIFF...). Both sides are built together by the same
// compiler, so they share these C++ types.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl {

// Called with the header's size and format name before any pixel is allocated:
// returns an error (one line) to refuse the file, or an empty string.
using OiioSizeCheck =
    std::function<std::string(long long width, long long height, int channels, const std::string& format)>;

struct OiioPlugin {
  int abiVersion;
  // Each returns false and sets `error` (one line) on failure.
  bool (*read)(const std::filesystem::path& path, const OiioSizeCheck& check, Image& image, std::string& error);
  // Encodes the image in the format of `name`'s extension into `bytes` (in memory, so that the
  // caller writes the file and sees every write error), or, for a format whose writer cannot
  // write to memory, into the file `fallback` directly (bytes left empty).
  bool (*write)(const std::filesystem::path& name, const std::filesystem::path& fallback, const Image& image,
                std::vector<unsigned char>& bytes, std::string& error);
};

inline constexpr int kOiioPluginAbi = 2;  // 2: the size check, in-memory writes
inline constexpr const char* kOiioPluginEntry = "brdfibl_oiio_plugin";

}  // namespace ibl
