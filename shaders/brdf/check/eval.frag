// --check pass 1: the BRDF at random L over the hemisphere (rgb), and the
// relative reciprocity error |f(L,V) - f(V,L)| / max(f) in alpha.
#include "brdf/check/common.glsl"
void main() {
  vec4 u = ibl_checkRandom();
  float z = u.x, r = sqrt(max(0.0, 1.0 - z * z)), phi = 2.0 * ibl_PI * u.y;
  vec3 L = normalize(r * cos(phi) * ibl_uX + r * sin(phi) * ibl_uY + z * ibl_uN);
  vec3 f = BRDF(L, ibl_uV, ibl_uN, ibl_uX, ibl_uY);
  vec3 g = BRDF(ibl_uV, L, ibl_uN, ibl_uX, ibl_uY);
  vec3 d = abs(f - g) / max(max(abs(f), abs(g)), vec3(1e-30));
  float recip = max(d.r, max(d.g, d.b));
  if (any(isnan(g)) || any(isinf(g)) || any(lessThan(g, vec3(0.0)))) f = vec3(-1.0);  // flagged on the host
  ibl_fragColour = vec4(f, recip);
}
