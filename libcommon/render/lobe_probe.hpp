#pragma once
// How wide a BRDF's lobe is, for the convolution's --convolution-definition auto:
// a short GPU probe draws stratified samples from the BRDF's own sampleBRDF at
// N = +Z and three view angles, and estimates with g = Y(f_r) N.L the
// effective solid angle Omega = (int g)^2 / int g^2 (a cap of solid angle S
// gives S; lambert gives 3 pi / 2). The narrowest of the three views counts.
#include "brdf/compiled_brdf.hpp"

namespace ibl::render {

struct LobeWidth {
  double effectiveSolidAngle = 0;  // sr
  double width = 0;                // sqrt(effectiveSolidAngle): an angular width in radians
};

// Needs a current GL context.
LobeWidth measureLobeWidth(const brdf::CompiledBrdf& brdf);

// Sub-cells per texel side so that a sub-cell is at most 1/kCellsPerLobe of
// the lobe's width: K = max(1, ceil(kCellsPerLobe (2 / F) / width)), 2/F the
// angular width of the largest texel (at a face's centre) of face size F.
inline constexpr double kCellsPerLobe = 4;
int autoDefinition(const LobeWidth& lobe, int faceSize);

}  // namespace ibl::render
