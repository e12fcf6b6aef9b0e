#pragma once
// Difference images between a test image and a reference, over the same
// channels and pixels as computeMetrics (comparison_layout.hpp).
#include <filesystem>

#include "image/image.hpp"
#include "metrics/image_metrics.hpp"

namespace ibl {

// Signed difference test - reference per compared channel, in float (the exact
// float result of the subtraction, NaN/Inf included), named after the
// reference's channels; pixels outside the mask are 0.
Image signedDifference(const Image& test, const Image& reference, const MetricOptions& options);

// False-colour map of the per-pixel error e = max over compared channels |x - y|:
// log10(e) maps linearly onto errorRamp (colour_ramp.hpp) from e = high * 1e-4
// (dark end, and everything smaller, zero included) to e = high (bright end),
// high being the largest e among compared pixels. Cyan: a NaN or Inf in either
// image; black: outside the mask. RGB, sRGB-encoded in [0, 1], for an 8-bit PNG.
// The metadata states the scale (ibl:diff-map, ibl:diff-low, ibl:diff-high).
Image errorFalseColour(const Image& test, const Image& reference, const MetricOptions& options);
inline constexpr int kFalseColourDecades = 4;

// .exr gets the signed difference, .png the false-colour map, written
// atomically through writeImage. Throws ToolError for another extension.
void writeDiffImage(const std::filesystem::path& path, const Image& test, const Image& reference,
                    const MetricOptions& options);
bool isDiffImagePath(const std::filesystem::path& path);  // .exr or .png, any case

}  // namespace ibl
