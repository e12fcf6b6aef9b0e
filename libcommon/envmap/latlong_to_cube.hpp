#pragma once
// Lat-long to cube conversion by exact footprint integration.
//
// The source is reconstructed bilinearly (linear in phi between column
// centres, linear in theta between row centres, wrapping in phi, clamped in
// theta). Each cube texel's value is the mean of that reconstruction over the
// texel's footprint on the sphere, integrated in (phi, cos theta), where
// d(omega) = d(phi) d(cos theta): along each meridian the footprint is one
// interval of theta, integrated in closed form; across meridians, one midpoint
// node per span between column centres and texel edges.
//
// Consequences: shrinking never aliases (every source texel under the
// footprint counts, by its area); enlarging is bilinear; and the sphere's
// integral is kept to quadrature accuracy, even for a sun of a few texels,
// which point-sampled filters get wrong by several percent.
#include "envmap/cube.hpp"
#include "image/image.hpp"

namespace ibl {

// Default face size for a lat-long map W pixels wide: the smallest multiple of 8
// >= W / pi. A cube texel at the centre of a face then subtends no more than a
// source texel on the equator (2/F <= 2 pi / W), and texels elsewhere on the face
// are smaller still, so the equator's detail is kept everywhere.
int defaultFaceSize(int latlongWidth);

// rgb: any channel count up to 4, width == 2 * height. Bilinear here; box in
// latlong_to_cube_box.hpp. The cube records which.
CubeMap latlongToCube(const Image& rgb, int faceSize, int threads,
                      Reconstruction reconstruction = Reconstruction::Bilinear);

}  // namespace ibl
