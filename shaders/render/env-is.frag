// Mode env-is: directions from envcdf's distribution of the unrotated map,
// rotated into the world; the pdf is unchanged by the rotation.
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 key = ibl_key(uint(ibl_uFirst + i));
    ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), ibl_unit2(ibl_randomBlock(key, 1u)));
    vec3 L = ibl_uEnvToWorld * e.direction;
    vec3 c = vec3(0.0);
    if (e.pdf > 0.0 && dot(s.N, L) > 0.0) c = ibl_finite(ibl_integrand(L, e.direction, s) / e.pdf, acc);
    ibl_addUnit(acc, c, 1.0);
  }
  ibl_writeAccum(acc);
}
