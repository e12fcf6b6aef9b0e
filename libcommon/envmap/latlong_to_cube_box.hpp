#pragma once
// Lat-long to cube conversion of the map taken as piecewise constant (box
// reconstruction): each lat-long texel is a constant over its exact cell
// (a column of phi, a row of theta), and each cube texel is that function's
// exact mean over the texel's footprint.
//
// How, exactly: in (phi, u = 1 - cos theta) the solid angle is d(phi) du and
// every lat-long cell is a rectangle, so by Green's theorem the integral of the
// map over a footprint is the loop integral, around its four edges, of
// Qc(u) d(phi), where Qc(u) is column c's integral of the map from the pole
// down to u (linear in u within a row). Each edge is a great-circle arc; split
// where it crosses a column's meridian or a row's latitude, each piece gives
// (Qc(u_k) - v u_k) dphi + v T, with T the integral of u d(phi) along the piece:
// the signed area of the spherical triangle (pole, ends), in closed form. Edges
// along meridians add nothing (d(phi) = 0). The only error is rounding.
#include "envmap/cube.hpp"
#include "image/image.hpp"

namespace ibl {

// rgb: any channel count up to 4, width == 2 * height.
CubeMap latlongToCubeBox(const Image& rgb, int faceSize, int threads);

}  // namespace ibl
