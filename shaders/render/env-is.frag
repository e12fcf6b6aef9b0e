// Mode env-is: directions from envcdf's distribution of the unrotated map,
// rotated into the world; the pdf is unchanged by the rotation. One cube fetch gives
// the radiance and (alpha) the texel's probability, so the pdf needs no second table fetch.
#include "render/lib/accumulate.glsl"
#include "env/env_sampling.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
  for (int i = 0; i < ibl_uCount; ++i) {
    uvec4 key = ibl_key(uint(ibl_uFirst + i));
    vec3 d = ibl_sampleEnvDirection(ibl_randomBlock(key, 0u), ibl_unit2(ibl_randomBlock(key, 1u)));
    vec3 L = ibl_uEnvToWorld * d;
    float cosine = dot(s.N, L);
    vec3 c = vec3(0.0);
    if (cosine > 0.0) {
      vec4 t = textureLod(ibl_uEnvCube, d, 0.0);
      float pdf = ibl_pdfEnvOfTexel(t.a, d);
      if (pdf > 0.0) c = ibl_finite(BRDF(L, s.V, s.N, s.X, s.Y) * t.rgb * (cosine / pdf), acc);
    }
    ibl_addUnit(acc, c, 1.0);
  }
  ibl_writeAccum(acc);
}
