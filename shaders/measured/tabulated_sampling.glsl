// --measured-sampling tabulated (libcommon/measured/tabulated_sampling.hpp):
// per theta_v bin, a piecewise-constant distribution over cells of
// (theta_l, phi_l - phi_v), uniform in solid angle inside a cell, mixed with a
// share of cosine sampling. pdfBRDF is the density sampleBRDF draws from.
uniform sampler2D ibl_uTabProbability;  // row = view bin, x = cell (theta-major)
uniform sampler2D ibl_uTabCdf;          // row = view bin, x = 0..cells, cdf[0] = 0
const int ibl_kTabViewBins = 32;
const int ibl_kTabThetaBins = 32;
const int ibl_kTabPhiBins = 64;
const float ibl_kTabCosineShare = 0.1;

int ibl_tabViewBin(vec3 v) {
  float thetaV = acos(clamp(v.z, -1.0, 1.0));
  return clamp(int(thetaV / (0.5 * ibl_PI) * float(ibl_kTabViewBins)), 0, ibl_kTabViewBins - 1);
}

// Solid angle of a cell of ring i.
float ibl_tabCellSolidAngle(int i) {
  float dt = 0.5 * ibl_PI / float(ibl_kTabThetaBins);
  return (cos(float(i) * dt) - cos(float(i + 1) * dt)) * (2.0 * ibl_PI / float(ibl_kTabPhiBins));
}

// l, v in the shading frame.
float ibl_tabPdfLocal(vec3 l, vec3 v) {
  if (l.z <= 0.0) return 0.0;
  float dt = 0.5 * ibl_PI / float(ibl_kTabThetaBins), dp = 2.0 * ibl_PI / float(ibl_kTabPhiBins);
  float phi = atan(l.y, l.x) - atan(v.y, v.x);
  phi = phi - 2.0 * ibl_PI * floor(phi / (2.0 * ibl_PI));
  int i = clamp(int(acos(clamp(l.z, -1.0, 1.0)) / dt), 0, ibl_kTabThetaBins - 1);
  int j = clamp(int(phi / dp), 0, ibl_kTabPhiBins - 1);
  float p = texelFetch(ibl_uTabProbability, ivec2(i * ibl_kTabPhiBins + j, ibl_tabViewBin(v)), 0).r;
  return (1.0 - ibl_kTabCosineShare) * p / ibl_tabCellSolidAngle(i) + ibl_kTabCosineShare * l.z / ibl_PI;
}

float pdfBRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  return ibl_tabPdfLocal(vec3(dot(L, X), dot(L, Y), dot(L, N)), vec3(dot(V, X), dot(V, Y), dot(V, N)));
}

vec3 sampleBRDF(vec2 u, vec3 V, vec3 N, vec3 X, vec3 Y, out float pdf) {
  vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
  vec3 l;
  if (u.x < ibl_kTabCosineShare) {
    float ux = u.x / ibl_kTabCosineShare;
    float r = sqrt(ux), phi = 2.0 * ibl_PI * u.y;
    l = vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - ux)));
  } else {
    float ux = (u.x - ibl_kTabCosineShare) / (1.0 - ibl_kTabCosineShare);
    int row = ibl_tabViewBin(v);
    // The last cell whose cdf is <= ux (cdf[0] = 0), by halving steps written
    // out: the driver's loop limit counts inner loop iterations too (gl/split_passes).
    int lo = 0;
#define IBL_TAB_STEP(s) if (texelFetch(ibl_uTabCdf, ivec2(lo + (s), row), 0).r <= ux) lo += (s);
    IBL_TAB_STEP(1024) IBL_TAB_STEP(512) IBL_TAB_STEP(256) IBL_TAB_STEP(128) IBL_TAB_STEP(64) IBL_TAB_STEP(32)
    IBL_TAB_STEP(16) IBL_TAB_STEP(8) IBL_TAB_STEP(4) IBL_TAB_STEP(2) IBL_TAB_STEP(1)
#undef IBL_TAB_STEP
    float c0 = texelFetch(ibl_uTabCdf, ivec2(lo, row), 0).r;
    float p = texelFetch(ibl_uTabProbability, ivec2(lo, row), 0).r;
    float w = clamp((ux - c0) / max(p, 1e-30), 0.0, 1.0);  // reused as the position in the cell
    int i = lo / ibl_kTabPhiBins, j = lo - i * ibl_kTabPhiBins;
    float dt = 0.5 * ibl_PI / float(ibl_kTabThetaBins), dp = 2.0 * ibl_PI / float(ibl_kTabPhiBins);
    float ct = mix(cos(float(i) * dt), cos(float(i + 1) * dt), w);
    float st = sqrt(max(0.0, 1.0 - ct * ct));
    float phi = atan(v.y, v.x) + (float(j) + u.y) * dp;
    l = vec3(st * cos(phi), st * sin(phi), ct);
  }
  vec3 L = normalize(l.x * X + l.y * Y + l.z * N);
  pdf = pdfBRDF(L, V, N, X, Y);
  return L;
}
