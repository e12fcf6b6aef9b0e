#include "image/pixel_check.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ibl {

namespace {
bool invalid(float v, bool allowNegative) {
  return !std::isfinite(v) || (!allowNegative && v < 0.0f);
}
}  // namespace

InvalidPixels findInvalidPixels(const Image& image, bool allowNegative) {
  InvalidPixels result;
  const std::size_t n = image.pixels.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!invalid(image.pixels[k], allowNegative)) continue;
    if (result.count++ == 0) {
      const std::size_t p = k / image.channels;
      result.firstX = static_cast<int>(p % image.width);
      result.firstY = static_cast<int>(p / image.width);
    }
  }
  return result;
}

std::size_t enforceValidRadiance(Image& image, const std::string& file, bool sanitize) {
  const InvalidPixels bad = findInvalidPixels(image);
  if (bad.count == 0) return 0;
  if (!sanitize)
    throw ToolError(file, std::to_string(bad.count) + " channel values are NaN, Inf or negative (first at pixel " +
                              std::to_string(bad.firstX) + "," + std::to_string(bad.firstY) +
                              "); pass --sanitize to set them to zero");
  for (float& v : image.pixels)
    if (invalid(v, false)) v = 0.0f;
  return bad.count;
}

}  // namespace ibl
