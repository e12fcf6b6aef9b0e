#pragma once
// The project's rule for NaN, Inf and negative radiance in input maps: an error
// that gives their count and first pixel, unless the user asks to zero them.
#include <cstddef>
#include <string>

#include "image/image.hpp"

namespace ibl {

struct InvalidPixels {
  std::size_t count = 0;  // channel values that are NaN, Inf or negative
  int firstX = -1, firstY = -1;
};

InvalidPixels findInvalidPixels(const Image& image, bool allowNegative = false);

// Negative colour values (alpha excluded, NaN not counted): radiance an output should never hold.
std::size_t countNegativeValues(const Image& image);

// Throws ToolError(file, ...) when invalid values exist and sanitize is false;
// with sanitize, zeroes them and returns how many there were.
std::size_t enforceValidRadiance(Image& image, const std::string& file, bool sanitize);

}  // namespace ibl
