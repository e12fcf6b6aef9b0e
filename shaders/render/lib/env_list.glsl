// Environment samples of a draw from its sample list (shaders/env/env_sample_list.frag,
// libcommon/render/montecarlo/env_sample_list.cpp; docs/env-sampling.md, "Environment sample lists").
// The list holds M = ibl_uEnvListMask + 1 draws from envcdf's distribution.
// random: M independent draws, fresh for every draw. A pixel takes entries (o + i) mod M,
//   i = 0, 1, ... < its samples in this draw (at most M, which the renderer's draw split
//   guarantees), from an offset o of its own: distinct entries, so a pixel's samples are
//   independent and identically distributed.
// sobol: the list is the block of M indices of the render's one scrambled Sobol sequence that
//   holds this draw's environment sequence indices; the pixel's sample of sequence index q takes
//   entry (q xor o) mod M, o the pixel's own seed: a digital shift of the index, so any
//   2^k-aligned run of the pixel's samples is an aligned block of the sequence, a (0, k, 2)-net.
uniform sampler2D ibl_uEnvListDirectionPdf;  // (world direction, pdfEnv)
uniform sampler2D ibl_uEnvListRadiance;      // (radiance, 0)
uniform uint ibl_uEnvListMask;               // M - 1, M a power of two
// Entry k is texel (k mod 64, k / 64) of a texture min(M, 64) wide
// (libcommon/render/montecarlo/env_sample_list.cpp): for M < 64, k < M is row 0 either way.
const uint ibl_kEnvListWidthBits = 6u;

struct ibl_EnvListEntry {
  vec3 L;         // world frame, unit
  float pdf;      // pdfEnv(L), solid angle
  vec3 radiance;  // of the rotated environment toward L
};

// Where a pixel's samples of one draw are in the list: pass-local sample s takes entry
// (s < wrap ? start + s : s - wrap) xor flip, i.e. (c + s) mod M xor flip for the draw's own c,
// in uint arithmetic for s in [ibl_uFirst, ibl_uFirst + M). Computed once before a sample loop: on
// llvmpipe every uniform read inside a loop is a per-lane load each iteration (texture fetches
// are calls there, so the loads are not hoisted), and the mask, the pass and the draw's first
// sample were 2 to 4 of them per sample (bench/RESULTS.md, 2026-12-21, env-is's cost under sobol).
struct ibl_EnvListCursor {
  uint start;
  uint wrap;
  uint flip;
};

// random: c = (o - first of draw) with this pixel's offset o in [0, M) for this draw, key
//   (pixel, pass, draw, seed ^ "offs"), flip 0: the pixel's samples are consecutive entries;
// sobol: c = the sequence index of sample 0 of technique d in this pass, flip the pixel's
//   index shift (its shuffle seed, mod M).
ibl_EnvListCursor ibl_envListCursor(ibl_Dimensions d) {
  uint mask = ibl_uEnvListMask;
  uint first = uint(ibl_uFirst);
#ifdef IBL_SAMPLER_SOBOL
  uint c = ibl_sequenceIndex(d, 0);
  uint flip = d.seeds.x & mask;
#else
  uint c = ibl_pcg4d(uvec4(ibl_pixelIndex(), ibl_uPass, first, ibl_uSeed ^ 0x6f666673u)).x - first;
  uint flip = 0u;
#endif
  // (c + s) mod M for s = first + j, j < M: start + s while below M, then s - wrap.
  uint startFirst = (c + first) & mask;  // the draw's first sample's entry, before the flip
  uint wrap = mask + 1u - startFirst + first;
  return ibl_EnvListCursor(startFirst - first, wrap, flip);
}

// The entry of pass-local environment sample s (in [ibl_uFirst, ibl_uFirst + ibl_uCount)).
ibl_EnvListEntry ibl_envListEntry(ibl_EnvListCursor c, int s) {
  uint u = uint(s);
  uint k = (u < c.wrap ? c.start + u : u - c.wrap) ^ c.flip;
  ivec2 t = ivec2(int(k & ((1u << ibl_kEnvListWidthBits) - 1u)), int(k >> ibl_kEnvListWidthBits));
  vec4 a = texelFetch(ibl_uEnvListDirectionPdf, t, 0);
  ibl_EnvListEntry e;
  e.L = a.xyz;
  e.pdf = a.w;
  e.radiance = texelFetch(ibl_uEnvListRadiance, t, 0).rgb;
  return e;
}
