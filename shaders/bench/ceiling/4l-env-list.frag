// Ceiling step 4L: env-is's samples from the draw's sample list (render/lib/env_list.glsl)
// instead of step 4's alias table and cube: the per-pixel offset and two texel fetches
// of a small table per sample, summed.
#include "render/lib/accumulate.glsl"
#include "render/lib/env_list.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  ibl_Dimensions dims = ibl_dimensions(1u, 0, ibl_uPassSamples);
  ibl_EnvListCursor list = ibl_envListCursor(dims);
  int end = ibl_uFirst + ibl_uCount;
  for (int si = ibl_uFirst; si < end; ++si) {
    ibl_EnvListEntry e = ibl_envListEntry(list, si);
    sum += e.radiance / e.pdf;
  }
  ibl_outSum = vec4(sum, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
