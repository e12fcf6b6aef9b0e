#include "metrics/colour_ramp.hpp"

#include <algorithm>
#include <cmath>

namespace ibl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLightness0 = 0.22, kLightness1 = 0.96;
constexpr double kHue0 = 265.0, kHueSweep = 200.0;  // degrees: blue, magenta, red, orange, yellow

bool inGamut(const Colour3& rgb) {
  constexpr double eps = 1e-9;
  return std::all_of(rgb.begin(), rgb.end(), [](double v) { return v >= -eps && v <= 1.0 + eps; });
}

Colour3 lab(double L, double chroma, double hueRadians) {
  return {L, chroma * std::cos(hueRadians), chroma * std::sin(hueRadians)};
}

}  // namespace

double errorRampLightness(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return kLightness0 + (kLightness1 - kLightness0) * t;
}

Colour3 errorRamp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double L = errorRampLightness(t);
  const double hue = (kHue0 + kHueSweep * t) * kPi / 180.0;
  // Most colourful mid-ramp, a little colour left at both ends.
  const double wanted = 0.04 + 0.14 * std::sin(kPi * t);
  double chroma = wanted;
  if (!inGamut(linearRgbFromOklab(lab(L, chroma, hue)))) {
    double lo = 0.0, hi = wanted;  // chroma 0 (a grey) is always in gamut
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (inGamut(linearRgbFromOklab(lab(L, mid, hue))) ? lo : hi) = mid;
    }
    chroma = lo;
  }
  const Colour3 rgb = linearRgbFromOklab(lab(L, chroma, hue));
  return {srgbEncode(std::clamp(rgb[0], 0.0, 1.0)), srgbEncode(std::clamp(rgb[1], 0.0, 1.0)),
          srgbEncode(std::clamp(rgb[2], 0.0, 1.0))};
}

}  // namespace ibl
