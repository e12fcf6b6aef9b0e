// The diff images and the colour ramp of the false-colour map.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "metrics/colour_ramp.hpp"
#include "metrics/diff_image.hpp"
#include "metrics/oklab.hpp"

using namespace ibl;

TEST(DiffImage, SignedDifferenceIsTestMinusReference) {
  Image test(2, 1, 4), reference(2, 1, 4);
  test.pixels = {0.5f, 0.25f, 1.0f, 1.0f, 0.1f, 0.2f, 0.3f, 1.0f};
  reference.pixels = {0.25f, 0.5f, 1.0f, 1.0f, 0.3f, 0.2f, 0.7f, 0.0f};
  const Image d = signedDifference(test, reference, {});
  ASSERT_EQ(d.channels, 3);
  EXPECT_EQ(d.channelNames, (std::vector<std::string>{"R", "G", "B"}));
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(d.pixels[p * 3 + c], test.pixels[p * 4 + c] - reference.pixels[p * 4 + c]);
  MetricOptions masked;
  masked.maskByReferenceAlpha = true;
  const Image dm = signedDifference(test, reference, masked);
  EXPECT_EQ(dm.at(1, 0, 0), 0.0f);  // reference alpha 0
  EXPECT_EQ(dm.at(0, 0, 0), 0.25f);
}

TEST(DiffImage, FalseColourScale) {
  // Errors 1 (the max), 1e-2, 0, NaN, masked out.
  Image test(5, 1, 2), reference(5, 1, 2);
  test.pixels = {1.0f, 1, 0.01f, 1, 0.0f, 1, std::numeric_limits<float>::quiet_NaN(), 1, 5.0f, 1};
  reference.pixels = {0.0f, 1, 0.0f, 1, 0.0f, 1, 0.0f, 1, 0.0f, 0};
  MetricOptions masked;
  masked.maskByReferenceAlpha = true;
  const Image map = errorFalseColour(test, reference, masked);
  auto colour = [&](int x) { return Colour3{map.at(x, 0, 0), map.at(x, 0, 1), map.at(x, 0, 2)}; };
  auto near = [](Colour3 a, Colour3 b) {
    return std::abs(a[0] - b[0]) < 1e-6 && std::abs(a[1] - b[1]) < 1e-6 && std::abs(a[2] - b[2]) < 1e-6;
  };
  EXPECT_TRUE(near(colour(0), errorRamp(1.0)));
  EXPECT_TRUE(near(colour(1), errorRamp(0.5)));  // 1e-2 is 2 of the 4 decades below the max
  EXPECT_TRUE(near(colour(2), errorRamp(0.0)));
  EXPECT_TRUE(near(colour(3), Colour3{0, 1, 1}));
  EXPECT_TRUE(near(colour(4), Colour3{0, 0, 0}));
  EXPECT_EQ(map.metadata.at("ibl:diff-high"), "1");
  EXPECT_EQ(map.metadata.at("ibl:diff-low"), "0.0001");
}

TEST(ColourRamp, LightnessRisesMonotonically) {
  double previous = -1.0;
  for (int i = 0; i <= 256; ++i) {
    const double t = i / 256.0;
    const Colour3 srgb = errorRamp(t);
    for (double v : srgb) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
    const Colour3 lab = oklabFromLinearRgb({srgbDecode(srgb[0]), srgbDecode(srgb[1]), srgbDecode(srgb[2])});
    EXPECT_NEAR(lab[0], errorRampLightness(t), 1e-6) << t;  // chroma clipped, never lightness
    EXPECT_GT(lab[0], previous);
    previous = lab[0];
  }
}

TEST(ColourRamp, OklabRoundTrip) {
  for (Colour3 rgb : {Colour3{1, 1, 1}, Colour3{1, 0, 0}, Colour3{0.2, 0.5, 0.9}}) {
    const Colour3 back = linearRgbFromOklab(oklabFromLinearRgb(rgb));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], rgb[c], 1e-6);
  }
  EXPECT_NEAR(oklabFromLinearRgb({1, 1, 1})[0], 1.0, 1e-6);
}
