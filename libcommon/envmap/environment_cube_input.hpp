#pragma once
// An environment given as either a cube file (any layout) or a lat-long map,
// as a cube: a lat-long map is converted exactly as latlong2cube does
// (readLatlong, then latlongToCube at --face-size or defaultFaceSize, with
// --reconstruction or bilinear), so converting first gives the same texels and
// the same hash.
#include <cstddef>
#include <filesystem>

#include <optional>

#include "envmap/cube.hpp"
#include "envmap/reconstruction.hpp"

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
// reconstruction: how a lat-long map is converted (unset: bilinear, latlong2cube's
// default); for a cube file, unset or the file's own (its brdfibl:reconstruction).
// NaN, Inf and negative values are an error unless sanitize (latlong2cube's rule).
EnvironmentCube readEnvironmentCube(const std::filesystem::path& path, int faceSize, bool sanitize, int threads,
                                    std::optional<Reconstruction> reconstruction = std::nullopt);

}  // namespace ibl
