#pragma once
// Counter-based random numbers (CONVENTIONS: a hash of pixel, pass, sample,
// seed), the same function as shaders/common/random.glsl so tests can
// reproduce what a shader drew. pcg4d is from Jarzynski and Olano 2020,
// "Hash functions for GPU rendering" (JCGT 9(3)).
//
// A sample's key is (pixel, pass, sample, seed); block b of its stream is
// pcg4d(pcg4d(key) + b): four 32-bit values per block, as many blocks as needed.
#include <array>
#include <cstdint>

namespace ibl::rng {

using U4 = std::array<std::uint32_t, 4>;

constexpr U4 pcg4d(U4 v) {
  for (auto& x : v) x = x * 1664525u + 1013904223u;
  v[0] += v[1] * v[3];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  v[3] += v[1] * v[2];
  for (auto& x : v) x ^= x >> 16u;
  v[0] += v[1] * v[3];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  v[3] += v[1] * v[2];
  return v;
}

constexpr U4 randomBlock(const U4& key, std::uint32_t block) {
  U4 h = pcg4d(key);
  for (auto& x : h) x += block;
  return pcg4d(h);
}

// The top 24 bits as a float in (0, 1), at the midpoints of 2^24 equal cells:
// exact in float, never 0 or 1.
constexpr float unitFloat(std::uint32_t r) {
  return static_cast<float>(r >> 8u) * (1.0f / 16777216.0f) + (1.0f / 33554432.0f);
}

}  // namespace ibl::rng
