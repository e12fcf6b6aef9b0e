// Ceiling step 1: the loop and one ibl_pcg4d per sample, summed.
#include "render/lib/accumulate.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  uvec4 key = ibl_key(uint(ibl_uFirst));
  for (int i = 0; i < ibl_uCount; ++i) sum += vec3(ibl_pcg4d(key + uvec4(0u, 0u, uint(i), 0u)).xyz >> 8u);
  ibl_outSum = vec4(sum * 1e-30, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
