#pragma once
// Conversions between lat-long maps and cube maps, both filtered:
// each output texel averages its footprint (solid-angle weighted) over a
// bilinear reconstruction of the input, with sub-samples at most one input
// texel apart. Bilinear tents at unit spacing sum to one, so every input texel
// inside the footprint gets the same weight: a box filter when shrinking (no
// aliasing, no skipped texel), plain bilinear when enlarging.
#include "envmap/cube.hpp"
#include "image/image.hpp"

namespace ibl {

// Default face size for a lat-long map W pixels wide: the smallest multiple of 8
// >= W / pi. A cube texel at the centre of a face then subtends no more than a
// source texel on the equator (2/F <= 2 pi / W), and texels elsewhere on the face
// are smaller still, so the equator's detail is kept everywhere.
int defaultFaceSize(int latlongWidth);

// Sub-samples per axis used for one output texel of angular size `texelAngle`
// when the input's texels measure `sourceAngle` (both in radians): one
// sub-sample per input texel crossed, between 1 and 32.
int subsamplesPerAxis(double texelAngle, double sourceAngle);

// rgb must have 3 channels, width == 2 * height.
CubeMap latlongToCube(const Image& rgb, int faceSize, int threads);
// Width W of the output (height W/2); the default is 4F.
Image cubeToLatlong(const CubeMap& cube, int width, int threads);

// Bilinear lookup of a cube map in direction d: neighbours beyond a face's edge
// are taken from the adjacent face (no seams). Writes `channels` floats.
void sampleCubeBilinear(const CubeMap& cube, const glm::dvec3& d, float* out);
// Bilinear lookup of a lat-long map at continuous (u, v): wraps in phi, clamps in theta.
void sampleLatlongBilinear(const Image& image, double u, double v, float* out);

}  // namespace ibl
