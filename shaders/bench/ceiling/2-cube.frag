// Ceiling step 2: + a cube fetch at a random direction.
#include "render/lib/accumulate.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  uvec4 key = ibl_key(uint(ibl_uFirst));
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 b = ibl_pcg4d(key + uvec4(0u, 0u, uint(i), 0u));
    sum += ibl_mapRadiance(vec3(b.xyz >> 8u) * (1.0 / 8388608.0) - 1.0);
  }
  ibl_outSum = vec4(sum, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
