// findInvalidPixels scans large images in parallel blocks: the count and the first
// pixel must be those of a plain scan, wherever the bad values fall.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "image/pixel_check.hpp"

using namespace ibl;

TEST(PixelCheck, ParallelScanFindsTheFirstBadValueAndCountsAll) {
  Image image(700, 500, 3);  // 1.05 M values: several blocks
  std::mt19937 rng(4);
  for (float& v : image.pixels) v = static_cast<float>(rng() % 1000) * 0.01f;
  const std::size_t n = image.pixels.size();
  const std::size_t at[] = {n - 1, 700000, 300001, 900000};
  const float bad[] = {-1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -0.5f};
  for (int k = 0; k < 4; ++k) image.pixels[at[k]] = bad[k];
  const InvalidPixels found = findInvalidPixels(image);
  EXPECT_EQ(found.count, 4u);
  const std::size_t first = 300001 / 3;
  EXPECT_EQ(found.firstX, static_cast<int>(first % 700));
  EXPECT_EQ(found.firstY, static_cast<int>(first / 700));
  EXPECT_EQ(findInvalidPixels(image, true).count, 2u);  // NaN and Inf only

  Image copy = image;
  EXPECT_THROW(enforceValidRadiance(copy, "x.exr", false), ToolError);
  EXPECT_EQ(enforceValidRadiance(copy, "x.exr", true), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(copy.pixels[at[k]], 0.0f);
  EXPECT_EQ(findInvalidPixels(copy).count, 0u);
  for (std::size_t k = 0; k < n; k += 9973) {
    if (k != at[0] && k != at[1] && k != at[2] && k != at[3]) {
      EXPECT_EQ(copy.pixels[k], image.pixels[k]);
    }
  }
}
