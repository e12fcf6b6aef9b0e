// Environment samples of a draw from its sample list (shaders/env/env_sample_list.frag,
// libcommon/render/montecarlo/env_sample_list.cpp; docs/brdf-render.md, "Environment sample lists").
// The list holds M = ibl_uEnvListMask + 1 independent draws from envcdf's distribution,
// fresh for every draw. A pixel takes entries (o + i) mod M, i = 0, 1, ... < its samples in
// this draw (at most M, which the renderer's draw split guarantees), from an offset o of its
// own: distinct entries, so a pixel's samples are independent and identically distributed.
uniform sampler2D ibl_uEnvListDirectionPdf;  // (world direction, pdfEnv)
uniform sampler2D ibl_uEnvListRadiance;      // (radiance, 0)
uniform uint ibl_uEnvListMask;               // M - 1, M a power of two
uniform int ibl_uEnvListWidthBits;           // log2 of the list texture's width

struct ibl_EnvListEntry {
  vec3 L;         // world frame, unit
  float pdf;      // pdfEnv(L), solid angle
  vec3 radiance;  // of the rotated environment toward L
};

// This pixel's offset o in [0, M) for this draw: key (pixel, pass, draw, seed ^ "offs").
uint ibl_envListOffset() {
  return ibl_pcg4d(uvec4(ibl_pixelIndex(), ibl_uPass, uint(ibl_uFirst), ibl_uSeed ^ 0x6f666673u)).x;
}

// Entry (o + i) mod M.
ibl_EnvListEntry ibl_envListEntry(uint o, int i) {
  uint k = (o + uint(i)) & ibl_uEnvListMask;
  uint widthMask = (1u << uint(ibl_uEnvListWidthBits)) - 1u;
  ivec2 t = ivec2(int(k & widthMask), int(k >> uint(ibl_uEnvListWidthBits)));
  vec4 a = texelFetch(ibl_uEnvListDirectionPdf, t, 0);
  ibl_EnvListEntry e;
  e.L = a.xyz;
  e.pdf = a.w;
  e.radiance = texelFetch(ibl_uEnvListRadiance, t, 0).rgb;
  return e;
}
