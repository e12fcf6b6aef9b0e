#pragma once
// Cube to lat-long conversion, for viewing and round trips: each lat-long texel
// averages (solid-angle weighted) K x K sub-samples of a seamless bilinear
// reconstruction of the cube, with K giving one sub-sample per cube texel
// crossed (bilinear tents at unit spacing sum to one, so every cube texel under
// the footprint counts), so shrinking does not alias; enlarging is bilinear.
#include "envmap/cube.hpp"
#include "image/image.hpp"

namespace ibl {

// Sub-samples per axis used for one output texel of angular size `texelAngle`
// when the input's texels measure `sourceAngle` (both in radians): one
// sub-sample per input texel crossed, between 1 and 32.
int subsamplesPerAxis(double texelAngle, double sourceAngle);

// Width W of the output (height W/2); the default is 4F.
Image cubeToLatlong(const CubeMap& cube, int width, int threads);

// Bilinear lookup of a cube map in direction d: neighbours beyond a face's edge
// are taken from the adjacent face (no seams). Writes `channels` floats.
void sampleCubeBilinear(const CubeMap& cube, const glm::dvec3& d, float* out);

}  // namespace ibl
