#include "image/image_io.hpp"

#include <algorithm>
#include <cctype>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "image/exr_io.hpp"
#include "image/oiio_plugin_loader.hpp"

namespace ibl {

namespace fs = std::filesystem;

namespace {

// EXR is recognised by its magic number, whatever the file is called.
bool isExrFile(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char magic[4] = {0, 0, 0, 0};
  const bool ok = std::fread(magic, 1, 4, f) == 4;
  std::fclose(f);
  return ok && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

}  // namespace

const std::vector<std::string>& losslessExrCompressions() {
  static const std::vector<std::string> names{"none", "zip", "zips", "piz", "rle"};
  return names;
}

Image readImage(const fs::path& path) {
  if (!fs::exists(path)) throw ToolError(path.string(), "no such file");
  if (fs::is_directory(path)) throw ToolError(path.string(), "is a folder, not an image");
  if (isExrFile(path)) return readExr(path);
  if (lowerExtension(path) == ".exr") throw ToolError(path.string(), "not an OpenEXR file (wrong magic number)");
  Image image;
  std::string error;
  if (!oiioPlugin(path).read(path, image, error)) throw ToolError(path.string(), error);
  return image;
}

void writeImageUncommitted(const AtomicOutput& out, const Image& image, const WriteOptions& options) {
  const fs::path& path = out.target();
  if (lowerExtension(path) == ".exr") {
    writeExr(out.tempPath(), image, options, path.string());
  } else {
    std::string error;
    if (!oiioPlugin(path).write(out.tempPath(), image, error)) throw ToolError(path.string(), error);
  }
}

void writeImage(const fs::path& path, const Image& image, const WriteOptions& options) {
  AtomicOutput out(path);
  writeImageUncommitted(out, image, options);
  out.commit();
}

}  // namespace ibl
