// --check's value scan (libcommon/brdf/check.cpp): one view per pixel, jittered
// inside its stratum of theta in [0, ibl_uMaxTheta] (x) and phi in [0, 2 pi) (y),
// so a scan sees as many views as pixels. At each: f and pdfBRDF at a random L
// over the whole sphere, sampleBRDF's L and pdf, and f and pdfBRDF there. Red: the
// ScanFlag bits of what was NaN, Inf or negative; green: |f - f'| / max(f, f')
// with f' in the frame turned by ibl_uRotation about N, at the random and at the
// sampled L, the larger (0 for an isotropic BRDF, up to rounding). ibl_uV is not
// used: each pixel has its own view.
#include "brdf/check/common.glsl"
uniform ivec2 ibl_uStrata;
uniform float ibl_uMaxTheta;
uniform float ibl_uRotation;

bool ibl_badValue(float v) {
  return isnan(v) || isinf(v) || v < 0.0;
}
bool ibl_badValue(vec3 v) {
  return ibl_badValue(v.r) || ibl_badValue(v.g) || ibl_badValue(v.b);
}

// The relative change from f to g, largest channel (0 where g is not a value).
float ibl_change(vec3 f, vec3 g) {
  if (ibl_badValue(g)) return 0.0;
  vec3 d = abs(f - g) / max(max(abs(f), abs(g)), vec3(1e-30));
  return max(d.r, max(d.g, d.b));
}

void main() {
  vec4 u = ibl_checkRandom();
  vec4 w = ibl_random4(uvec4(uvec2(gl_FragCoord.xy), ibl_uSeed, 0x7f4a7c15u));
  float theta = (floor(gl_FragCoord.x) + u.x) / float(ibl_uStrata.x) * ibl_uMaxTheta;
  float phiV = (floor(gl_FragCoord.y) + u.y) / float(ibl_uStrata.y) * 2.0 * ibl_PI;
  vec3 V = normalize(sin(theta) * (cos(phiV) * ibl_uX + sin(phiV) * ibl_uY) + cos(theta) * ibl_uN);
  float z = 2.0 * u.z - 1.0, r = sqrt(max(0.0, 1.0 - z * z)), phiL = 2.0 * ibl_PI * u.w;
  vec3 L = normalize(r * cos(phiL) * ibl_uX + r * sin(phiL) * ibl_uY + z * ibl_uN);

  int flags = 0;
  vec3 f = BRDF(L, V, ibl_uN, ibl_uX, ibl_uY);
  if (ibl_badValue(f)) flags |= 1;
  if (ibl_badValue(pdfBRDF(L, V, ibl_uN, ibl_uX, ibl_uY))) flags |= 2;
  float pdf = 0.0;
  vec3 Ls = sampleBRDF(w.xy, V, ibl_uN, ibl_uX, ibl_uY, pdf);
  if (ibl_badValue(pdf) || any(isnan(Ls)) || any(isinf(Ls))) {
    flags |= 4;
  } else if (pdf > 0.0) {
    if (ibl_badValue(BRDF(Ls, V, ibl_uN, ibl_uX, ibl_uY)) || ibl_badValue(pdfBRDF(Ls, V, ibl_uN, ibl_uX, ibl_uY)))
      flags |= 8;
  }

  // The anisotropy probe at the random L and at the sampled one: a lobe thin in
  // one direction (Ward alpha_x 1e-3) is rarely met by random L.
  float c = cos(ibl_uRotation), s = sin(ibl_uRotation);
  vec3 X2 = c * ibl_uX + s * ibl_uY, Y2 = c * ibl_uY - s * ibl_uX;
  float aniso = 0.0;
  if (flags == 0) {
    aniso = ibl_change(f, BRDF(L, V, ibl_uN, X2, Y2));
    if (pdf > 0.0) aniso = max(aniso, ibl_change(BRDF(Ls, V, ibl_uN, ibl_uX, ibl_uY), BRDF(Ls, V, ibl_uN, X2, Y2)));
  }
  ibl_fragColour = vec4(float(flags), aniso, 0.0, 0.0);
}
