#include "image/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <new>

#include "core/address_space.hpp"
#include "core/atomic_output.hpp"
#include "core/checked_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/limits.hpp"
#include "core/text.hpp"
#include "image/exr_io.hpp"
#include "image/oiio_plugin_loader.hpp"

namespace ibl {

namespace fs = std::filesystem;

namespace {

bool hasExrMagic(const InputFile& file) {
  unsigned char magic[4] = {0, 0, 0, 0};
  return file.readAt(magic, 4, 0) == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

// The most float bytes a file of a format can decode to per stored byte (the
// EXR walk has its own, per compression): PFM stores each float as it is;
// Radiance RLE packs a run of 127 equal bytes into 2, 190 float bytes per
// stored byte for RGB; deflate (PNG, TIFF) expands at most 1032 to 1, and an
// 8-bit value becomes a 4-byte float; other formats are given the same ceiling.
std::uint64_t maxFloatBytesPerStoredByte(const std::string& format) {
  if (format == "pfm") return 1;
  if (format == "hdr") return 192;
  return 4 * 1032 + 4;
}

}  // namespace

const std::vector<std::string>& losslessExrCompressions() {
  static const std::vector<std::string> names{"none", "zip", "zips", "piz", "rle"};
  return names;
}

std::string imageSizeProblem(long long width, long long height, int channels, std::uint64_t fileBytes,
                             const std::string& format, const std::string& name) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  limits::check(limits::kInputPixels, static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height),
                "its header's size " + size, name);
  const double floatBytes = 4.0 * static_cast<double>(width) * static_cast<double>(height) * channels;
  const double most = static_cast<double>(fileBytes) * static_cast<double>(maxFloatBytesPerStoredByte(format));
  if (floatBytes > most)
    return "cannot read image: its " + format + " header says " + size + " x " + std::to_string(channels) +
           " channels, more than its " + std::to_string(fileBytes) + " bytes can hold";
  // OpenImageIO decodes on worker threads, where running out of memory aborts the process:
  // ask first for the floats and as much again for its native copy.
  const auto needed = static_cast<std::size_t>(2 * floatBytes) + (std::size_t(64) << 20);
  if (!addressSpaceAvailable(needed))
    return addressSpaceShortage("reading its " + size + " x " + std::to_string(channels) + " channels", needed);
  return "";
}

Image readImage(const fs::path& path) {
  const std::string name = path.string();
  try {
    std::uint64_t fileBytes = 0;
    {
      const InputFile file(path, "image");
      fileBytes = file.size();
      if (hasExrMagic(file)) return readExr(path);
    }
    if (lowerExtension(path) == ".exr") throw ToolError(name, "not an OpenEXR file (wrong magic number)");
    Image image;
    std::string error;
    const OiioSizeCheck check = [&](long long w, long long h, int c, const std::string& format) {
      return imageSizeProblem(w, h, c, fileBytes, format, name);
    };
    const OiioPlugin& plugin = oiioPlugin(path);
    // Some of OpenImageIO's readers take the whole file into memory as they open it, before the check.
    const auto opening = static_cast<std::size_t>(fileBytes) + (std::size_t(64) << 20);
    if (!addressSpaceAvailable(opening)) throw ToolError(name, addressSpaceShortage("opening it", opening));
    if (!plugin.read(path, check, image, error)) throw ToolError(name, error);
    return image;
  } catch (const std::bad_alloc&) {
    throw ToolError(name, "out of memory reading the image");
  }
}

void writeImageUncommitted(const AtomicOutput& out, const Image& image, const WriteOptions& options) {
  const fs::path& path = out.target();
  if (lowerExtension(path) == ".exr") {
    writeExr(out.tempPath(), image, options, path.string());
    return;
  }
  std::vector<unsigned char> bytes;
  std::string error;
  if (!oiioPlugin(path).write(path, out.tempPath(), image, bytes, error)) throw ToolError(path.string(), error);
  if (bytes.empty()) return;  // a writer without in-memory output wrote the temporary itself
  CheckedFile file(out.tempPath(), path.string(), "image");
  file.write(bytes.data(), bytes.size());
  file.finish();
}

void writeImage(const fs::path& path, const Image& image, const WriteOptions& options) {
  AtomicOutput out(path);
  writeImageUncommitted(out, image, options);
  out.commit();
}

void writeImagesTogether(const std::vector<std::pair<fs::path, const Image*>>& files, const WriteOptions& options) {
  std::vector<std::unique_ptr<AtomicOutput>> outputs;
  for (const auto& [path, image] : files) {
    outputs.push_back(std::make_unique<AtomicOutput>(path));
    writeImageUncommitted(*outputs.back(), *image, options);
  }
  for (auto& out : outputs) out->commit();
}

}  // namespace ibl
