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
uniform int ibl_uEnvListWidthBits;           // log2 of the list texture's width

struct ibl_EnvListEntry {
  vec3 L;         // world frame, unit
  float pdf;      // pdfEnv(L), solid angle
  vec3 radiance;  // of the rotated environment toward L
};

// random: this pixel's offset o in [0, M) for this draw, key (pixel, pass, draw, seed ^ "offs");
// sobol: the pixel's index shift for the environment technique d (its shuffle seed).
uint ibl_envListOffset(ibl_Dimensions d) {
#ifdef IBL_SAMPLER_SOBOL
  return d.seeds.x;
#else
  return ibl_pcg4d(uvec4(ibl_pixelIndex(), ibl_uPass, uint(ibl_uFirst), ibl_uSeed ^ 0x6f666673u)).x;
#endif
}

// The entry of pass-local environment sample s of technique d: random (o + s - first of draw) mod M.
ibl_EnvListEntry ibl_envListEntry(uint o, ibl_Dimensions d, int s) {
#ifdef IBL_SAMPLER_SOBOL
  uint k = (ibl_sequenceIndex(d, s) ^ o) & ibl_uEnvListMask;
#else
  uint k = (o + uint(s - ibl_uFirst)) & ibl_uEnvListMask;
#endif
  uint widthMask = (1u << uint(ibl_uEnvListWidthBits)) - 1u;
  ivec2 t = ivec2(int(k & widthMask), int(k >> uint(ibl_uEnvListWidthBits)));
  vec4 a = texelFetch(ibl_uEnvListDirectionPdf, t, 0);
  ibl_EnvListEntry e;
  e.L = a.xyz;
  e.pdf = a.w;
  e.radiance = texelFetch(ibl_uEnvListRadiance, t, 0).rgb;
  return e;
}
