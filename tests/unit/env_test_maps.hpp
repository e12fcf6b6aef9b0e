#pragma once
// Small cube maps the envcdf tests share: deterministic, built in memory.
#include <cstdint>

#include "core/random.hpp"
#include "envmap/cube.hpp"

namespace ibl::test {

// Every texel a value in [lo, hi) from the project's hash (seeded), RGB.
inline CubeMap hashedCube(int F, float lo, float hi, std::uint32_t seed) {
  CubeMap cube(F, 3);
  std::uint32_t n = 0;
  for (auto& face : cube.faces)
    for (float& v : face) v = lo + (hi - lo) * rng::unitFloat(rng::pcg4d({n++, seed, 7u, 11u})[0]);
  return cube;
}

// One colour everywhere, with texel (face, i, j) set to sun.
inline CubeMap sunCube(int F, int channels, float sky, float sun, int face, int i, int j) {
  CubeMap cube(F, channels);
  for (auto& f : cube.faces)
    for (float& v : f) v = sky;
  float* t = cube.texel(face, i, j);
  for (int c = 0; c < channels; ++c) t[c] = sun;
  return cube;
}

}  // namespace ibl::test
