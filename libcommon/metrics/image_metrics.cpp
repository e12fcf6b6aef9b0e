#include "metrics/image_metrics.hpp"

#include <cmath>
#include <limits>

#include "metrics/comparison_layout.hpp"

namespace ibl {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sums {
  double sq = 0.0, abs = 0.0, rel = 0.0;
  void add(const Sums& o) {
    sq += o.sq;
    abs += o.abs;
    rel += o.rel;
  }
};

void count(float v, NonFiniteCounts& counts) {
  if (std::isnan(v))
    ++counts.nan;
  else if (std::isinf(v))
    ++counts.inf;
}

// Keeps the first location of the largest error (strict >, scan order).
void track(ErrorLocation& max, double error, int x, int y, int channel) {
  if (error > max.error || max.x < 0) max = {error, x, y, channel};
}

ErrorStats finish(const Sums& sums, double values, double peak, const ErrorLocation& max) {
  ErrorStats s;
  if (values <= 0) {
    s.mse = s.rmse = s.mae = s.relMse = s.psnr = kNaN;
    s.max = {kNaN, -1, -1, -1};
    return s;
  }
  s.mse = sums.sq / values;
  s.rmse = std::sqrt(s.mse);
  s.mae = sums.abs / values;
  s.relMse = sums.rel / values;
  s.psnr = 10.0 * std::log10(peak * peak / s.mse);  // +inf for identical images
  s.max = max;
  return s;
}

}  // namespace

ImageMetrics computeMetrics(const Image& test, const Image& reference, const MetricOptions& options) {
  const ComparisonLayout layout = planComparison(test, reference, options.maskByReferenceAlpha);
  const int C = layout.channelCount();
  ImageMetrics m;
  m.width = reference.width;
  m.height = reference.height;
  m.channelNames = layout.names;
  m.totalPixels = reference.pixelCount();

  std::vector<Sums> channelSums(C);
  std::vector<ErrorLocation> channelMax(C);
  ErrorLocation overallMax;
  double referenceMax = -std::numeric_limits<double>::infinity();
  std::vector<double> x(C), y(C);
  for (int py = 0; py < reference.height; ++py) {
    // Row sums first, then into the totals: keeps the rounding of large images small.
    std::vector<Sums> rowSums(C);
    for (int px = 0; px < reference.width; ++px) {
      if (!layout.inMask(reference, px, py)) {
        ++m.maskedOutPixels;
        continue;
      }
      bool finite = true;
      for (int c = 0; c < C; ++c) {
        const float tv = test.at(px, py, layout.testChannels[c]);
        const float rv = reference.at(px, py, layout.referenceChannels[c]);
        count(tv, m.testNonFinite);
        count(rv, m.referenceNonFinite);
        finite = finite && std::isfinite(tv) && std::isfinite(rv);
        x[c] = tv;
        y[c] = rv;
      }
      if (!finite) {
        ++m.nonFinitePixels;
        continue;
      }
      ++m.comparedPixels;
      for (int c = 0; c < C; ++c) {
        const double d = x[c] - y[c];
        rowSums[c].sq += d * d;
        rowSums[c].abs += std::abs(d);
        rowSums[c].rel += d * d / (y[c] * y[c] + kRelMseEpsilon);
        track(channelMax[c], std::abs(d), px, py, c);
        track(overallMax, std::abs(d), px, py, c);
        if (y[c] > referenceMax) referenceMax = y[c];
      }
    }
    for (int c = 0; c < C; ++c) channelSums[c].add(rowSums[c]);
  }

  m.peakGiven = options.peak.has_value();
  m.peak = m.peakGiven ? *options.peak : (m.comparedPixels > 0 ? referenceMax : kNaN);
  const double n = static_cast<double>(m.comparedPixels);
  Sums all;
  for (int c = 0; c < C; ++c) {
    all.add(channelSums[c]);
    m.perChannel.push_back(finish(channelSums[c], n, m.peak, channelMax[c]));
  }
  m.overall = finish(all, n * C, m.peak, overallMax);
  return m;
}

double metricValue(const ErrorStats& stats, Metric metric) {
  switch (metric) {
    case Metric::Mse:
      return stats.mse;
    case Metric::Rmse:
      return stats.rmse;
    case Metric::Mae:
      return stats.mae;
    case Metric::RelMse:
      return stats.relMse;
    case Metric::Psnr:
      return stats.psnr;
    case Metric::Max:
      return stats.max.error;
  }
  return kNaN;
}

}  // namespace ibl
