#pragma once
// Oklab (Björn Ottosson, 2020) to and from linear Rec.709 RGB: a colour space
// where equal steps look roughly equal, used to build the error colour ramp.
#include <array>

namespace ibl {

using Colour3 = std::array<double, 3>;

Colour3 linearRgbFromOklab(const Colour3& lab);
Colour3 oklabFromLinearRgb(const Colour3& rgb);

// The sRGB transfer function, linear [0,1] to encoded [0,1], and back.
double srgbEncode(double linear);
double srgbDecode(double encoded);

}  // namespace ibl
