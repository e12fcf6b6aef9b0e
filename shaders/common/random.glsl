// Counter-based random numbers, the same function as libcommon/core/random.hpp
// (CONVENTIONS: a hash of pixel, pass, sample, seed). ibl_pcg4d: Jarzynski and
// Olano 2020, "Hash functions for GPU rendering" (JCGT 9(3)).
// Block b of a sample's stream is ibl_pcg4d(ibl_pcg4d(key) + b), key = (pixel, pass, sample, seed).

uvec4 ibl_pcg4d(uvec4 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

uvec4 ibl_randomBlock(uvec4 key, uint block) {
  return ibl_pcg4d(ibl_pcg4d(key) + uvec4(block));
}

// The top 24 bits as a float in (0, 1), at cell midpoints: exact, never 0 or 1.
float ibl_unitFloat(uint r) {
  return float(r >> 8u) * (1.0 / 16777216.0) + (1.0 / 33554432.0);
}

// The first two words of a block as a point of (0, 1)^2.
vec2 ibl_unit2(uvec4 bits) {
  return vec2(ibl_unitFloat(bits.x), ibl_unitFloat(bits.y));
}
