// Counter-based random numbers for the BRDF checks: pcg4d (Jarzynski and Olano
// 2020, "Hash functions for GPU rendering") of (pixel x, pixel y, pass, seed).
// Named apart from shaders/common/ so the renderer's own generator can differ.
uvec4 ibl_pcg4d(uvec4 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
  return v;
}

// Four uniform numbers in [0, 1): the top 24 bits, so 1.0 is never reached.
vec4 ibl_random4(uvec4 counter) {
  return vec4(ibl_pcg4d(counter) >> 8u) * (1.0 / 16777216.0);
}
