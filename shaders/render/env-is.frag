// Mode env-is: directions from envcdf's distribution of the unrotated map, rotated into
// the world (the pdf is unchanged by the rotation), taken from the draw's sample list:
// each entry already holds the world direction, its pdf and the radiance there.
#include "render/lib/accumulate.glsl"
#include "render/lib/env_list.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  ibl_Dimensions dims = ibl_dimensions(1u, 0, ibl_uPassSamples);
  ibl_EnvListCursor list = ibl_envListCursor(dims);
  // The bound once, before the loop (a uniform read in the loop is a load every iteration).
  int end = ibl_uFirst + ibl_uCount;
  for (int si = ibl_uFirst; si < end; ++si) {
    ibl_EnvListEntry e = ibl_envListEntry(list, si);
    float cosine = dot(s.N, e.L);
    vec3 c = vec3(0.0);
    if (cosine > 0.0 && e.pdf > 0.0)
      c = ibl_finite(BRDF(e.L, s.V, s.N, s.X, s.Y) * e.radiance * (cosine / e.pdf), acc);
    ibl_addUnit(acc, c, 1.0);
  }
  ibl_writeAccum(acc);
}
