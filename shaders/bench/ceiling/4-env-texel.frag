// Ceiling step 4 (env-is from here): the project's random blocks, the alias table's
// texel choice (ibl_sampleEnv without the direction inside the texel: its centre) and a
// cube fetch there, summed.
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 key = ibl_key(uint(ibl_uFirst + i));
    ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), vec2(0.5));
    sum += ibl_mapRadiance(e.direction);
  }
  ibl_outSum = vec4(sum, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
