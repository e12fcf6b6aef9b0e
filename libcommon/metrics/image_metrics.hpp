#pragma once
// Error metrics between a test image and a reference, as CONVENTIONS defines
// them ("Image metrics"): over the compared pixels and channels (see
// comparison_layout.hpp), test x, reference y, accumulated in double:
//   MSE = mean (x - y)^2, RMSE = sqrt(MSE), MAE = mean |x - y|,
//   relMSE = mean (x - y)^2 / (y^2 + 0.01), PSNR = 10 log10(peak^2 / MSE),
//   max |x - y| with its pixel and channel (the first in scan order on ties).
// "Overall" averages over pixels and channels together; per channel over pixels.
//
// Non-finite values: a pixel where either image has a NaN or Inf in a compared
// channel is left out of every metric (and of the default peak) and counted in
// nonFinitePixels; the NaN and Inf values of each image are counted apart.
// Pixels outside the mask count for nothing, NaN/Inf included.
// With no pixel compared every metric is NaN.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "metrics/metric_kind.hpp"

namespace ibl {

// relMSE's term in the denominator: a reference value below sqrt(0.01) = 0.1 counts as 0.1.
inline constexpr double kRelMseEpsilon = 0.01;

struct MetricOptions {
  bool maskByReferenceAlpha = false;  // compare only where the reference's alpha != 0
  std::optional<double> peak;         // PSNR peak; default: the reference's max compared value
};

struct ErrorLocation {
  double error = 0.0;  // |x - y|
  int x = -1, y = -1;  // pixel; -1 when nothing was compared
  int channel = -1;    // index into ImageMetrics::channelNames
};

struct ErrorStats {
  double mse = 0.0, rmse = 0.0, mae = 0.0, relMse = 0.0, psnr = 0.0;
  ErrorLocation max;
};

struct NonFiniteCounts {
  std::size_t nan = 0, inf = 0;  // channel values, compared channels, inside the mask
  std::size_t total() const { return nan + inf; }
};

struct ImageMetrics {
  int width = 0, height = 0;
  std::vector<std::string> channelNames;  // compared channels, the reference's names
  std::size_t totalPixels = 0;
  std::size_t maskedOutPixels = 0;  // reference alpha == 0 under --mask alpha
  std::size_t nonFinitePixels = 0;  // inside the mask, left out for a NaN/Inf in either image
  std::size_t comparedPixels = 0;   // what the metrics average over
  double peak = 0.0;                // the PSNR peak used
  bool peakGiven = false;           // peak came from the options
  ErrorStats overall;
  std::vector<ErrorStats> perChannel;  // same order as channelNames
  NonFiniteCounts testNonFinite, referenceNonFinite;
};

// Throws ComparisonError (comparison_layout.hpp) when the images cannot be compared.
ImageMetrics computeMetrics(const Image& test, const Image& reference, const MetricOptions& options = {});

// One metric of a set of statistics (max: the max error).
double metricValue(const ErrorStats& stats, Metric metric);

}  // namespace ibl
