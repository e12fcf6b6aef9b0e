#pragma once
// A perceptually ordered colour ramp for error maps: Oklab lightness rises
// linearly from dark violet-blue (t = 0) through magenta, red and orange to
// pale yellow (t = 1), so brighter always means larger, also in grey print.
// Green and cyan are off the ramp, free to flag special pixels.
#include "metrics/oklab.hpp"

namespace ibl {

// The ramp colour at t in [0, 1] (clamped), sRGB-encoded in [0, 1]. Where the
// ideal colour is outside the sRGB gamut its chroma is reduced, never its
// lightness or hue, so the ordering holds exactly.
Colour3 errorRamp(double t);

// The Oklab lightness the ramp aims for at t (what the ramp's test checks).
double errorRampLightness(double t);

}  // namespace ibl
