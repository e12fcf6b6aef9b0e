#include "render/session/render_output.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/output_guard.hpp"
#include "core/text.hpp"
#include "image/image_io.hpp"

namespace ibl::render {

std::vector<std::filesystem::path> exportFiles(const std::filesystem::path& exportPath) {
  const std::string ext = lowerExtension(exportPath.string());
  if (ext.empty()) {
    std::filesystem::path exr = exportPath, png = exportPath;
    exr += ".exr";
    png += ".png";
    return {exr, png};
  }
  if (ext == ".exr" || ext == ".png") return {exportPath};
  throw ToolError(exportPath.string(), "--export: give a path without extension, or ending in .exr or .png",
                  kExitUsage);
}

std::vector<std::filesystem::path> declareExportFiles(const std::filesystem::path& exportPath, bool variance,
                                                      const std::string& owner,
                                                      const std::vector<std::string>& companions) {
  std::vector<std::filesystem::path> files = exportFiles(exportPath);
  bool exr = false;
  for (const auto& file : files) {
    declareOutput(file, owner);
    if (lowerExtension(file.string()) != ".exr") continue;
    exr = true;
    if (!variance) continue;
    std::filesystem::path v = file;
    declareOutput(v.replace_extension(".variance.exr"), owner);
    for (const std::string& suffix : companions) {
      std::filesystem::path c = file;
      declareOutput(c.replace_extension(suffix), owner);
    }
  }
  if (variance && !exr)
    throw ToolError(exportPath.string(),
                    "--variance writes PATH.variance.exr beside the EXR, and this export is PNG only", kExitUsage);
  return files;
}

float srgbEncode(float linear) {
  const float x = std::clamp(std::isnan(linear) ? 0.0f : linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

Image toneMapped(const Image& linear, double exposureEv) {
  Image out = linear;
  const float scale = static_cast<float>(std::exp2(exposureEv));
  const int alpha = linear.alphaChannel();
  for (std::size_t p = 0; p < linear.pixelCount(); ++p)
    for (int c = 0; c < linear.channels; ++c) {
      float& v = out.pixels[p * linear.channels + c];
      v = c == alpha ? std::clamp(v, 0.0f, 1.0f) : srgbEncode(v * scale);
    }
  return out;
}

void writeRenderOutputs(const std::filesystem::path& exportPath, const Image& colour, const Image* variance,
                        double exposureEv, const std::map<std::string, Image>& companions) {
  // Every file is written to its temporary first and all are renamed at the
  // end, so a failure (a full disk) leaves none of them, not an EXR without its PNG.
  std::vector<std::unique_ptr<AtomicOutput>> outputs;
  const auto write = [&](const std::filesystem::path& file, const Image& image) {
    outputs.push_back(std::make_unique<AtomicOutput>(file));
    writeImageUncommitted(*outputs.back(), image);
  };
  for (const auto& file : exportFiles(exportPath)) {
    if (lowerExtension(file.string()) == ".exr") {
      write(file, colour);
      if (variance) {
        std::filesystem::path v = file;
        v.replace_extension(".variance.exr");
        Image copy = *variance;
        copy.metadata = colour.metadata;
        copy.metadata["brdfibl:content"] = "variance of each pixel's mean";
        write(v, copy);
        for (const auto& [suffix, image] : companions) {
          std::filesystem::path c = file;
          Image withMetadata = image;
          withMetadata.metadata = colour.metadata;
          for (const auto& [key, value] : image.metadata) withMetadata.metadata[key] = value;
          write(c.replace_extension(suffix), withMetadata);
        }
      }
    } else {
      Image png = toneMapped(colour, exposureEv);
      png.metadata.clear();
      write(file, png);
    }
  }
  for (auto& out : outputs) out->commit();
}

}  // namespace ibl::render
