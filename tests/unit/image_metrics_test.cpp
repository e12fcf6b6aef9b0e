// computeMetrics on tiny images whose metrics are worked out by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "metrics/comparison_layout.hpp"
#include "metrics/image_metrics.hpp"

using namespace ibl;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Image makeImage(int w, int h, int c, std::vector<float> values) {
  Image image(w, h, c);
  image.pixels.assign(values.begin(), values.end());
  return image;
}

// Dyadic values, so every difference and square below is exact in float and double.
// test:      (0.5, 0.25, 1.0)  (0.0, 0.75, 0.5)
// reference: (0.25, 0.25, 0.5) (0.5, 0.25, 0.5)
// test - ref: (0.25, 0, 0.5)   (-0.5, 0.5, 0)
Image handTest() {
  return makeImage(2, 1, 3, {0.5f, 0.25f, 1.0f, 0.0f, 0.75f, 0.5f});
}
Image handReference() {
  return makeImage(2, 1, 3, {0.25f, 0.25f, 0.5f, 0.5f, 0.25f, 0.5f});
}

// The same pixels with a fourth (alpha) channel.
Image withAlpha(const Image& rgb, std::vector<float> alpha) {
  Image out(rgb.width, rgb.height, 4);
  for (std::size_t p = 0; p < rgb.pixelCount(); ++p) {
    for (int c = 0; c < 3; ++c) out.pixels[p * 4 + c] = rgb.pixels[p * 3 + c];
    out.pixels[p * 4 + 3] = alpha[p];
  }
  return out;
}

void expectHandOverall(const ImageMetrics& m) {
  const double mse = (0.0625 + 0.25 + 0.25 + 0.25) / 6.0;  // 0.8125 / 6
  EXPECT_DOUBLE_EQ(m.overall.mse, mse);
  EXPECT_DOUBLE_EQ(m.overall.rmse, std::sqrt(mse));
  EXPECT_DOUBLE_EQ(m.overall.mae, (0.25 + 0.5 + 0.5 + 0.5) / 6.0);
  // (x - y)^2 / (y^2 + 0.01): y = 0.25 where the square is 0.0625 and 0.25, y = 0.5 for the other two.
  EXPECT_DOUBLE_EQ(m.overall.relMse, (0.0625 / 0.0725 + 0.25 / 0.26 + 0.25 / 0.26 + 0.25 / 0.0725) / 6.0);
  EXPECT_DOUBLE_EQ(m.peak, 0.5);  // the reference's max
  EXPECT_DOUBLE_EQ(m.overall.psnr, 10.0 * std::log10(0.25 / mse));
  // |d| = 0.5 three times: pixel (0, 0) B comes first in scan order.
  EXPECT_DOUBLE_EQ(m.overall.max.error, 0.5);
  EXPECT_EQ(m.overall.max.x, 0);
  EXPECT_EQ(m.overall.max.y, 0);
  EXPECT_EQ(m.overall.max.channel, 2);
}

}  // namespace

TEST(ImageMetrics, HandComputedOverall) {
  const ImageMetrics m = computeMetrics(handTest(), handReference());
  EXPECT_EQ(m.totalPixels, 2u);
  EXPECT_EQ(m.comparedPixels, 2u);
  EXPECT_EQ(m.channelNames, (std::vector<std::string>{"R", "G", "B"}));
  expectHandOverall(m);
}

TEST(ImageMetrics, HandComputedPerChannel) {
  const ImageMetrics m = computeMetrics(handTest(), handReference());
  ASSERT_EQ(m.perChannel.size(), 3u);
  const ErrorStats& r = m.perChannel[0];
  const ErrorStats& g = m.perChannel[1];
  const ErrorStats& b = m.perChannel[2];
  EXPECT_DOUBLE_EQ(r.mse, (0.0625 + 0.25) / 2);
  EXPECT_DOUBLE_EQ(g.mse, 0.25 / 2);
  EXPECT_DOUBLE_EQ(b.mse, 0.25 / 2);
  EXPECT_DOUBLE_EQ(r.mae, 0.75 / 2);
  EXPECT_DOUBLE_EQ(g.relMse, 0.25 / 0.0725 / 2);
  EXPECT_DOUBLE_EQ(b.relMse, 0.25 / 0.26 / 2);
  EXPECT_DOUBLE_EQ(r.psnr, 10.0 * std::log10(0.25 / r.mse));  // the overall peak for every channel
  EXPECT_EQ(r.max.x, 1);
  EXPECT_EQ(g.max.x, 1);
  EXPECT_EQ(b.max.x, 0);
  EXPECT_DOUBLE_EQ(r.max.error, 0.5);
  // Overall = the mean of the channel means when every channel has the same pixels.
  EXPECT_DOUBLE_EQ(m.overall.mse, (r.mse + g.mse + b.mse) / 3);
}

TEST(ImageMetrics, AlphaIsNotCompared) {
  const Image test = withAlpha(handTest(), {1.0f, 0.0f});
  const Image reference = withAlpha(handReference(), {0.0f, 1.0f});
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_EQ(m.channelNames.size(), 3u);
  expectHandOverall(m);
}

TEST(ImageMetrics, SingleChannelImage) {
  // test 1, 0.5; reference 0.5, 0.5: d = 0.5, 0.
  const ImageMetrics m = computeMetrics(makeImage(2, 1, 1, {1.0f, 0.5f}), makeImage(2, 1, 1, {0.5f, 0.5f}));
  EXPECT_EQ(m.channelNames, (std::vector<std::string>{"Y"}));
  EXPECT_DOUBLE_EQ(m.overall.mse, 0.125);
  EXPECT_DOUBLE_EQ(m.overall.mae, 0.25);
  EXPECT_DOUBLE_EQ(m.overall.relMse, 0.25 / 0.26 / 2);
  EXPECT_DOUBLE_EQ(m.overall.psnr, 10.0 * std::log10(0.25 / 0.125));
  EXPECT_EQ(m.overall.max.x, 0);
}

TEST(ImageMetrics, LuminanceAlphaComparesLuminanceOnly) {
  const Image test = makeImage(1, 1, 2, {0.75f, 1.0f});
  const Image reference = makeImage(1, 1, 2, {0.25f, 0.0f});
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_EQ(m.channelNames, (std::vector<std::string>{"Y"}));
  EXPECT_DOUBLE_EQ(m.overall.mse, 0.25);
}

TEST(ImageMetrics, ExtraChannelsPastRgbAreIgnored) {
  Image test = makeImage(1, 1, 5, {0.5f, 0.5f, 0.5f, 1.0f, 100.0f});
  Image reference = makeImage(1, 1, 5, {0.5f, 0.5f, 0.25f, 1.0f, -3.0f});
  test.channelNames = reference.channelNames = {"R", "G", "B", "A", "Z"};
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_EQ(m.channelNames, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_DOUBLE_EQ(m.overall.mse, 0.0625 / 3);
}

TEST(ImageMetrics, ChannelsFoundByName) {
  // An EXR may list channels in another order; R, G, B are matched by name.
  Image test = makeImage(1, 1, 4, {1.0f, 0.25f, 0.5f, 0.75f});  // A B G R
  test.channelNames = {"A", "B", "G", "R"};
  const Image reference = makeImage(1, 1, 3, {0.75f, 0.5f, 0.0f});  // R G B
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_DOUBLE_EQ(m.overall.mse, 0.0625 / 3);  // only B differs: 0.25 vs 0
  EXPECT_EQ(m.overall.max.channel, 2);
}

TEST(ImageMetrics, MaskByReferenceAlpha) {
  // Reference alpha 0 on pixel 1: only pixel 0, d = (0.25, 0, 0.5), is compared.
  const Image test = withAlpha(handTest(), {0.0f, 0.0f});  // the test's alpha plays no part
  const Image reference = withAlpha(handReference(), {0.5f, 0.0f});
  MetricOptions options;
  options.maskByReferenceAlpha = true;
  const ImageMetrics m = computeMetrics(test, reference, options);
  EXPECT_EQ(m.comparedPixels, 1u);
  EXPECT_EQ(m.maskedOutPixels, 1u);
  EXPECT_DOUBLE_EQ(m.overall.mse, (0.0625 + 0.25) / 3);
  EXPECT_DOUBLE_EQ(m.peak, 0.5);
  EXPECT_EQ(m.overall.max.x, 0);
}

TEST(ImageMetrics, MaskNeedsReferenceAlpha) {
  MetricOptions options;
  options.maskByReferenceAlpha = true;
  try {
    computeMetrics(withAlpha(handTest(), {1, 1}), handReference(), options);
    FAIL() << "no error";
  } catch (const ComparisonError& e) {
    EXPECT_TRUE(e.aboutReference());
  }
}

TEST(ImageMetrics, MismatchesThrow) {
  EXPECT_THROW(computeMetrics(handTest(), makeImage(1, 2, 3, std::vector<float>(6, 0.0f))), ComparisonError);
  EXPECT_THROW(computeMetrics(handTest(), makeImage(2, 1, 1, {0.0f, 0.0f})), ComparisonError);
}

TEST(ImageMetrics, NonFinitePixelsAreLeftOutAndCounted) {
  // Pixel 1 has a NaN in the test, pixel 2 an Inf in the reference; pixel 0 alone is compared.
  Image test = makeImage(3, 1, 3, {0.5f, 0.5f, 0.5f, kNaN, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});
  Image reference = makeImage(3, 1, 3, {0.25f, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, kInf, -kInf});
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_EQ(m.comparedPixels, 1u);
  EXPECT_EQ(m.nonFinitePixels, 2u);
  EXPECT_EQ(m.testNonFinite.nan, 1u);
  EXPECT_EQ(m.testNonFinite.inf, 0u);
  EXPECT_EQ(m.referenceNonFinite.nan, 0u);
  EXPECT_EQ(m.referenceNonFinite.inf, 2u);
  EXPECT_DOUBLE_EQ(m.overall.mse, 0.0625 / 3);
  EXPECT_DOUBLE_EQ(m.peak, 0.5);  // from pixel 0: the Inf does not become the peak
  EXPECT_TRUE(std::isfinite(m.overall.psnr));
}

TEST(ImageMetrics, NothingComparedGivesNaN) {
  const ImageMetrics m = computeMetrics(makeImage(1, 1, 1, {kNaN}), makeImage(1, 1, 1, {0.0f}));
  EXPECT_EQ(m.comparedPixels, 0u);
  EXPECT_TRUE(std::isnan(m.overall.mse));
  EXPECT_TRUE(std::isnan(m.overall.psnr));
  EXPECT_EQ(m.overall.max.x, -1);
}

TEST(ImageMetrics, MaxLocationIsTheFirstLargestInScanOrder) {
  // 3 x 2, one channel: the largest error 0.75 at (2, 0) and (1, 1).
  const Image test = makeImage(3, 2, 1, {0.0f, 0.5f, 0.75f, 0.0f, 0.75f, 0.0f});
  const Image reference(3, 2, 1);
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_DOUBLE_EQ(m.overall.max.error, 0.75);
  EXPECT_EQ(m.overall.max.x, 2);
  EXPECT_EQ(m.overall.max.y, 0);
}

TEST(ImageMetrics, PeakOptionAndIdenticalImages) {
  MetricOptions options;
  options.peak = 2.0;
  const ImageMetrics m = computeMetrics(handTest(), handReference(), options);
  EXPECT_TRUE(m.peakGiven);
  EXPECT_DOUBLE_EQ(m.overall.psnr, 10.0 * std::log10(4.0 / m.overall.mse));
  const ImageMetrics same = computeMetrics(handReference(), handReference());
  EXPECT_EQ(same.overall.mse, 0.0);
  EXPECT_TRUE(std::isinf(same.overall.psnr) && same.overall.psnr > 0);
}

TEST(ImageMetrics, LargeImageAccumulatesInDouble) {
  // 2048 x 2048 with |d| = 1e-4 everywhere: a float sum would drift far off.
  const int n = 2048;
  Image test(n, n, 1), reference(n, n, 1);
  for (float& v : test.pixels) v = 1.0001f;
  for (float& v : reference.pixels) v = 1.0f;
  const double d = static_cast<double>(1.0001f) - 1.0;
  const ImageMetrics m = computeMetrics(test, reference);
  EXPECT_NEAR(m.overall.mse, d * d, d * d * 1e-12);
  EXPECT_NEAR(m.overall.mae, d, d * 1e-12);
}
