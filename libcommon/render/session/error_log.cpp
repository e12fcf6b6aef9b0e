#include "render/session/error_log.hpp"

#include <cstdio>
#include <fstream>
#include <utility>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "metrics/image_metrics.hpp"

namespace ibl::render {

ErrorLog::ErrorLog(const std::filesystem::path& reference, std::string sampler)
    : referencePath_(reference), reference_(toRgb(readImage(reference))), sampler_(std::move(sampler)) {}

void ErrorLog::record(int pass, long long spp, double seconds, const Image& colour, unsigned long long nanCount) {
  if (colour.width != reference_.width || colour.height != reference_.height)
    throw ToolError(referencePath_.string(), "is " + std::to_string(reference_.width) + "x" +
                                                 std::to_string(reference_.height) + ", the render " +
                                                 std::to_string(colour.width) + "x" + std::to_string(colour.height));
  Image rgb = toRgb(Image(colour));
  const ImageMetrics m = computeMetrics(rgb, reference_);
  char row[256];
  std::snprintf(row, sizeof row, "%d,%lld,%.6f,%.9g,%.9g,%llu,", pass, spp, seconds, m.overall.mse, m.overall.relMse,
                nanCount);
  csv_ += row + sampler_ + "\n";
}

void ErrorLog::write(const std::filesystem::path& path) const {
  writeFileAtomically(path, {csv_}, "the error log");
}

}  // namespace ibl::render
