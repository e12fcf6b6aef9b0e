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

// body(b, k0, k1) for each block b of values [k0, k1) of n, blocks spread over every core.
template <class Body>
void forEachBlock(std::size_t n, Body&& body) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  parallelFor(blocks, blocks > 1 ? 0 : 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) body(b, b * kBlock, std::min(n, (b + 1) * kBlock));
  });
}
}  // namespace

InvalidPixels findInvalidPixels(const Image& image, bool allowNegative) {
  const std::size_t n = image.pixels.size();
  std::vector<BlockCount> counts((n + kBlock - 1) / kBlock);
  forEachBlock(n, [&](std::size_t b, std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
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
  forEachBlock(image.pixels.size(), [&](std::size_t, std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k)
      if (invalid(image.pixels[k], false)) image.pixels[k] = 0.0f;
  });
  return bad.count;
}

std::size_t countNegativeValues(const Image& image) {
  const int alpha = image.alphaChannel();
  std::size_t count = 0;
  for (std::size_t k = 0; k < image.pixels.size(); ++k)
    if (image.pixels[k] < 0.0f && static_cast<int>(k % image.channels) != alpha) ++count;
  return count;
}

}  // namespace ibl
