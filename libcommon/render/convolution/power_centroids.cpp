#include "render/convolution/power_centroids.hpp"

#include <cmath>

#include "core/error.hpp"
#include "envmap/env_weighting.hpp"

namespace ibl::render {

PowerCentroids levelZeroCentroids(const CubeMap& cube) {
  PowerCentroids out;
  const int f = out.faceSize = cube.faceSize;
  out.sums.assign(static_cast<std::size_t>(cube::kFaces) * f * f, glm::dvec3(0.0));
  const cube::FaceSolidAngles solidAngles(f);
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < f; ++j)
      for (int i = 0; i < f; ++i) {
        const double y = texelMeasure(cube.texel(face, i, j), cube.channels, EnvWeighting::Luminance);
        if (!(y > 0)) continue;
        out.sums[(static_cast<std::size_t>(face) * f + j) * f + i] =
            y * solidAngles.at(i, j) * cube::texelCenterDirection(face, i, j, f);
      }
  return out;
}

PowerCentroids coarserCentroids(const PowerCentroids& finer) {
  if (finer.faceSize % 2 != 0 || finer.faceSize < 2)
    throw ToolError("", "a cube of face size " + std::to_string(finer.faceSize) + " has no coarser level");
  PowerCentroids out;
  const int f = out.faceSize = finer.faceSize / 2;
  out.sums.resize(static_cast<std::size_t>(cube::kFaces) * f * f);
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < f; ++j)
      for (int i = 0; i < f; ++i)
        out.sums[(static_cast<std::size_t>(face) * f + j) * f + i] =
            finer.at(face, 2 * i, 2 * j) + finer.at(face, 2 * i + 1, 2 * j) + finer.at(face, 2 * i, 2 * j + 1) +
            finer.at(face, 2 * i + 1, 2 * j + 1);
  return out;
}

}  // namespace ibl::render
