// Ceiling step 3 (the brief's "GGX sample + cube fetch"): sampleBRDF's direction, then a cube fetch.
#include "render/lib/accumulate.glsl"
void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  vec3 sum = vec3(0.0);
  uvec4 key = ibl_key(uint(ibl_uFirst));
  for (int i = 0; i < ibl_uCount; ++i) {
    float pdf;
    vec3 L = sampleBRDF(ibl_unit2(ibl_pcg4d(key + uvec4(0u, 0u, uint(i), 0u))), s.V, s.N, s.X, s.Y, pdf);
    sum += ibl_mapRadiance(ibl_worldToMap(L));
  }
  ibl_outSum = vec4(sum, float(ibl_uCount));
  ibl_outMoments = vec4(0.0);
}
