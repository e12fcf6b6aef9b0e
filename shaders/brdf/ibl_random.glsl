// Random numbers for the BRDF checks: the project's counter-based generator
// (common/random.glsl) keyed by (pixel x, pixel y, pass, seed).
#include "common/random.glsl"

// Four uniform numbers in [0, 1): the top 24 bits, so 1.0 is never reached.
vec4 ibl_random4(uvec4 counter) {
  return vec4(ibl_pcg4d(counter) >> 8u) * (1.0 / 16777216.0);
}
