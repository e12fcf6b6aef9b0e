#include "metrics/diff_image.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/text.hpp"
#include "image/image_io.hpp"
#include "metrics/colour_ramp.hpp"
#include "metrics/comparison_layout.hpp"
#include "metrics/metrics_report.hpp"

namespace ibl {

namespace fs = std::filesystem;


Image signedDifference(const Image& test, const Image& reference, const MetricOptions& options) {
  const ComparisonLayout layout = planComparison(test, reference, options.maskByReferenceAlpha);
  const int C = layout.channelCount();
  Image out(reference.width, reference.height, C);
  out.channelNames = layout.names;
  out.metadata["ibl:diff-map"] = "signed difference test - reference";
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (!layout.inMask(reference, x, y)) continue;
      for (int c = 0; c < C; ++c)
        out.at(x, y, c) = test.at(x, y, layout.testChannels[c]) - reference.at(x, y, layout.referenceChannels[c]);
    }
  return out;
}

Image errorFalseColour(const Image& test, const Image& reference, const MetricOptions& options) {
  const ComparisonLayout layout = planComparison(test, reference, options.maskByReferenceAlpha);
  const int C = layout.channelCount();
  // Per-pixel error; -1 outside the mask, NaN where either image is non-finite.
  std::vector<double> error(reference.pixelCount(), -1.0);
  double high = 0.0;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (!layout.inMask(reference, x, y)) continue;
      double e = 0.0;
      bool finite = true;
      for (int c = 0; c < C; ++c) {
        const double tv = test.at(x, y, layout.testChannels[c]);
        const double rv = reference.at(x, y, layout.referenceChannels[c]);
        finite = finite && std::isfinite(tv) && std::isfinite(rv);
        e = std::max(e, std::abs(tv - rv));
      }
      if (!finite) e = std::numeric_limits<double>::quiet_NaN();
      error[static_cast<std::size_t>(y) * reference.width + x] = e;
      if (std::isfinite(e)) high = std::max(high, e);
    }
  const double low = high * std::pow(10.0, -kFalseColourDecades);

  Image out(reference.width, reference.height, 3);
  for (std::size_t p = 0; p < error.size(); ++p) {
    const double e = error[p];
    Colour3 rgb{0.0, 0.0, 0.0};
    if (std::isnan(e))
      rgb = {0.0, 1.0, 1.0};
    else if (e >= 0.0)
      rgb = errorRamp(high > 0.0 && e > low ? std::log10(e / low) / kFalseColourDecades : 0.0);
    for (int c = 0; c < 3; ++c) out.pixels[p * 3 + c] = static_cast<float>(rgb[c]);
  }
  out.metadata["ibl:diff-map"] = "max over channels of |test - reference|, log10 scale over " +
                                 std::to_string(kFalseColourDecades) +
                                 " decades from ibl:diff-low (dark violet, and below) to ibl:diff-high (pale yellow); "
                                 "cyan: NaN or Inf in either image; black: masked out";
  out.metadata["ibl:diff-low"] = formatNumber(low);
  out.metadata["ibl:diff-high"] = formatNumber(high);
  return out;
}

bool isDiffImagePath(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".exr" || ext == ".png";
}

void writeDiffImage(const fs::path& path, const Image& test, const Image& reference, const MetricOptions& options) {
  const std::string ext = lowerExtension(path);
  if (ext == ".exr")
    writeImage(path, signedDifference(test, reference, options));
  else if (ext == ".png")
    writeImage(path, errorFalseColour(test, reference, options));
  else
    throw ToolError(path.string(), "a diff image must be .exr (signed difference) or .png (false colour)");
}

}  // namespace ibl
