#include "render/accumulation.hpp"

#include <algorithm>

namespace ibl::render {

Resolved resolve(const Accumulation& a, Background background) {
  Resolved r;
  const int w = a.sum.width, h = a.sum.height;
  r.colour = Image(w, h, 4);
  r.colour.channelNames = {"R", "G", "B", "A"};
  r.variance = Image(w, h, 3);
  r.variance.channelNames = {"R", "G", "B"};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double n = a.sum.at(x, y, 3);
      r.nanCount += static_cast<std::uint64_t>(a.moments.at(x, y, 3));
      if (n > 0) {
        ++r.objectPixels;
        r.samples += n;
        const double units = n / a.samplesPerUnit;
        for (int c = 0; c < 3; ++c) {
          const double mean = a.sum.at(x, y, c) / n;
          r.colour.at(x, y, c) = static_cast<float>(mean);
          // Unbiased sample variance of the units, divided by their number.
          const double second = a.moments.at(x, y, c) / units;
          const double var = units > 1 ? std::max(0.0, second - mean * mean) / (units - 1) : 0.0;
          r.variance.at(x, y, c) = static_cast<float>(var);
        }
        r.colour.at(x, y, 3) = 1;
      } else {
        for (int c = 0; c < 3; ++c)
          r.colour.at(x, y, c) = background == Background::Env ? a.background.at(x, y, c) : 0.0f;
        r.colour.at(x, y, 3) = background == Background::Transparent ? 0.0f : 1.0f;
      }
    }
  return r;
}

}  // namespace ibl::render
