#include "render/accumulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

// Unbiased variance of one value from m samples with sum s and sum q of squares about the shift c,
// q = sum (v - c)^2 (0 below 2 samples): the mean's distance from c, s / m - c, is small against
// the values when c is one of them, so q / m - (s / m - c)^2 does not cancel as q / m - mean^2 would.
double sampleVariance(double s, double q, double m, double c) {
  if (m < 2) return 0;
  const double offset = s / m - c;
  return std::max(0.0, q / m - offset * offset) * m / (m - 1);
}

double shiftAt(const ibl::Image& shift, int x, int y, int c) {
  return shift.pixels.empty() ? 0.0 : shift.at(x, y, c);
}

}  // namespace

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
        const bool twoKinds = !a.envSum.pixels.empty();
        const double nEnv = twoKinds ? a.envSum.at(x, y, 3) : n;
        // The samples are finite (NaN/Inf ones are zeroed and counted), so a non-finite sum is
        // an overflow: the variance is then unknown, never the 0 or NaN the formula would give.
        bool overflow = false;
        for (int c = 0; c < 3; ++c) {
          overflow |= !std::isfinite(a.sum.at(x, y, c)) || !std::isfinite(a.moments.at(x, y, c));
          if (twoKinds) overflow |= !std::isfinite(a.envSum.at(x, y, c)) || !std::isfinite(a.brdfSquares.at(x, y, c));
        }
        r.overflowPixels += overflow;
        for (int c = 0; c < 3; ++c) {
          const double sum = a.sum.at(x, y, c);
          r.colour.at(x, y, c) = static_cast<float>(sum / n);
          double var = 0;
          if (twoKinds) {
            const double envSum = a.envSum.at(x, y, c);
            var = (nEnv * sampleVariance(envSum, a.moments.at(x, y, c), nEnv, shiftAt(a.shift, x, y, c)) +
                   (n - nEnv) * sampleVariance(sum - envSum, a.brdfSquares.at(x, y, c), n - nEnv,
                                               shiftAt(a.shiftBrdf, x, y, c))) /
                  (n * n);
          } else {
            var = sampleVariance(sum, a.moments.at(x, y, c), n, shiftAt(a.shift, x, y, c)) / n;
          }
          r.variance.at(x, y, c) = overflow ? std::numeric_limits<float>::infinity() : static_cast<float>(var);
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
