// Ceiling step 6: + the rotation, the horizon test and the BRDF x cosine (env-is's
// integrand), summed: env-is without its bookkeeping (NaN test, squares, count).
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 key = ibl_key(uint(ibl_uFirst + i));
    ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), ibl_unit2(ibl_randomBlock(key, 1u)));
    vec3 L = ibl_uEnvToWorld * e.direction;
    if (e.pdf > 0.0 && dot(s.N, L) > 0.0) sum += ibl_integrand(L, e.direction, s) / e.pdf;
  }
  ibl_outSum = vec4(sum, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
