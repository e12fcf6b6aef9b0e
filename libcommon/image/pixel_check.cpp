#include "image/pixel_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace ibl {

namespace {
bool invalid(float v, bool allowNegative) {
  return !std::isfinite(v) || (!allowNegative && v < 0.0f);
}

// Values per block of the parallel scans: a 2k x 1k RGB map is 24 blocks. Smaller
// images take one thread (starting threads would cost more than the scan).
constexpr std::size_t kBlock = std::size_t(1) << 18;

struct BlockCount {
  std::size_t count = 0, first = std::numeric_limits<std::size_t>::max();
};
}  // namespace

InvalidPixels findInvalidPixels(const Image& image, bool allowNegative) {
  const std::size_t n = image.pixels.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<BlockCount> counts(blocks);
  parallelFor(blocks, blocks > 1 ? 0 : 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b)
      for (std::size_t k = b * kBlock, last = std::min(n, k + kBlock); k < last; ++k) {
        if (!invalid(image.pixels[k], allowNegative)) continue;
        if (counts[b].count++ == 0) counts[b].first = k;
      }
  });
  InvalidPixels result;
  std::size_t first = std::numeric_limits<std::size_t>::max();
  for (const BlockCount& c : counts) {
    result.count += c.count;
    first = std::min(first, c.first);
  }
  if (result.count > 0) {
    const std::size_t p = first / image.channels;
    result.firstX = static_cast<int>(p % image.width);
    result.firstY = static_cast<int>(p / image.width);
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
  const std::size_t n = image.pixels.size(), blocks = (n + kBlock - 1) / kBlock;
  parallelFor(blocks, blocks > 1 ? 0 : 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin * kBlock, last = std::min(n, end * kBlock); k < last; ++k)
      if (invalid(image.pixels[k], false)) image.pixels[k] = 0.0f;
  });
  return bad.count;
}

}  // namespace ibl
