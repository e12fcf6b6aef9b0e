#pragma once
// An environment given as either a cube file (any layout) or a lat-long map,
// as a cube: a lat-long map is converted exactly as latlong2cube does
// (readLatlong, then latlongToCube at --face-size or defaultFaceSize), so
// converting first gives the same texels and the same hash.
#include <cstddef>
#include <filesystem>

#include "envmap/cube.hpp"

namespace ibl {

struct EnvironmentCube {
  CubeMap cube;
  std::size_t sanitizedValues = 0;  // NaN, Inf or negative values zeroed by sanitize
  bool fromLatlong = false;
};

// A cube file (any layout; '%' for faces) under the same rule: NaN, Inf and negative
// values are an error naming the face, unless sanitize zeroes them (cube2latlong).
struct CheckedCube {
  CubeMap cube;
  std::size_t sanitizedValues = 0;
};
CheckedCube readCheckedCube(const std::filesystem::path& path, bool sanitize);

// faceSize 0: the lat-long default; for a cube file, faceSize must be 0 or its own size.
// NaN, Inf and negative values are an error unless sanitize (latlong2cube's rule).
EnvironmentCube readEnvironmentCube(const std::filesystem::path& path, int faceSize, bool sanitize, int threads);

}  // namespace ibl
