#pragma once
// The interface of the OpenImageIO plug-in (libcommon/oiio_plugin/). Linking
// OpenImageIO costs every process about 0.6 s at start-up here (Debian's build
// pulls in some 250 shared libraries), more than a whole cube conversion; so
// EXR, the format the tools exchange, is read and written with OpenEXR
// directly, and the plug-in is loaded with dlopen only for other formats
// (Radiance HDR, PFM, PNG, TIFF...). Both sides are built together by the same
// compiler, so they share these C++ types.
#include <filesystem>
#include <string>

#include "image/image.hpp"

namespace ibl {

struct OiioPlugin {
  int abiVersion;
  // Each returns false and sets `error` (one line) on failure.
  bool (*read)(const std::filesystem::path& path, Image& image, std::string& error);
  bool (*write)(const std::filesystem::path& path, const Image& image, std::string& error);
};

inline constexpr int kOiioPluginAbi = 1;
inline constexpr const char* kOiioPluginEntry = "brdfibl_oiio_plugin";

}  // namespace ibl
