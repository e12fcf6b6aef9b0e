// The render modes' random numbers (docs/brdf-render.md, "Samplers"): every mode asks
// ibl_sample2 for its dimensions, and IBL_SAMPLER_SOBOL picks the sampler.
// Dimension pairs, the random sampler's blocks: 0 uniform's hemisphere point, 1 the
// environment sample (its list slot), 2 the BRDF's sample, 3 one-sample mis's technique choice (x).
// A technique's samples of a pass are the pass-local indices [first, first + perPass).
//   random: key (pixel, pass, s, seed), block = pair (common/random.glsl), as before samplers.
//   sobol:  sequence index pass * perPass + (s - first) of an Owen-scrambled Sobol (0, 2)-sequence
//           (common/sobol.glsl), shuffled and scrambled per pixel and pair by seeds from
//           (pixel, pair, seed): pass p continues where pass p - 1 ended.
#include "common/sobol.glsl"

uniform int ibl_uPassSamples;  // N: samples per pixel and pass

struct ibl_Dimensions {
  uint pair;
  int first;
  int perPass;
  uvec3 seeds;  // sobol: index shuffle, x and y scrambles
  // sobol: the sequence index of pass-local sample 0, pass * perPass - first, worked out here,
  // before the sample loops: on llvmpipe a uniform read inside a loop is a per-lane load
  // every iteration (docs/samplers.md, bench/samplers.sh).
  uint base;
};

ibl_Dimensions ibl_dimensions(uint pair, int first, int perPass) {
  ibl_Dimensions d;
  d.pair = pair;
  d.first = first;
  d.perPass = perPass;
  d.base = ibl_uPass * uint(perPass) - uint(first);
#ifdef IBL_SAMPLER_SOBOL
  d.seeds = ibl_pcg4d(uvec4(ibl_pixelIndex(), pair, ibl_uSeed, 0x736f626cu)).xyz;  // "sobl"
#else
  d.seeds = uvec3(0u);
#endif
  return d;
}

// Sample s's index in its technique's sequence (wraps at 2^32).
uint ibl_sequenceIndex(ibl_Dimensions d, int s) {
  return d.base + uint(s);
}

// Dimensions (2 pair, 2 pair + 1) of pass-local sample s, in (0, 1)^2.
vec2 ibl_sample2(ibl_Dimensions d, int s) {
#ifdef IBL_SAMPLER_SOBOL
  uvec2 b = ibl_sobolOwen2(ibl_sequenceIndex(d, s), d.seeds);
  return vec2(ibl_unitFloat(b.x), ibl_unitFloat(b.y));
#else
  return ibl_unit2(ibl_randomBlock(ibl_key(uint(s)), d.pair));
#endif
}
