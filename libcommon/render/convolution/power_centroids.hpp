#pragma once
// Where a coarse texel's light comes from: per texel of a cube level, the sum of
// its level-0 texels' centre directions weighted by their power (luminance x
// solid angle), in map space. A coarser level evaluates each texel at this
// centroid rather than at its centre, so the first-order error of merging
// four children (the power's offset from the centre times the gradient of
// f_r cos) cancels (docs/brdf-render.md, "--level").
#include <vector>

#include <glm/glm.hpp>

#include "envmap/cube.hpp"

namespace ibl::render {

struct PowerCentroids {
  int faceSize = 0;
  std::vector<glm::dvec3> sums;  // (face F + j) F + i: unnormalised; zero where the texels are black

  const glm::dvec3& at(int face, int i, int j) const {
    return sums[(static_cast<std::size_t>(face) * faceSize + j) * faceSize + i];
  }
};

// Level 0: each texel's centre direction times its power.
PowerCentroids levelZeroCentroids(const CubeMap& cube);
// The next level: each texel the sum of its four children's (F even, as coarserLevel).
PowerCentroids coarserCentroids(const PowerCentroids& finer);

}  // namespace ibl::render
