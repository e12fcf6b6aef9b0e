// --measured-sampling tabulated (libcommon/measured/tabulated_sampling.hpp):
// per theta_v bin, a density over (theta_l, phi_l - phi_v) cells, bilinear in
// (cos theta_l, phi) between node values, mixed with a share of cosine
// sampling. pdfBRDF is exactly the density sampleBRDF draws from.
uniform sampler2D ibl_uTabDensity;  // row = view bin, x = node (theta-major, 64 per ring, phi wraps)
uniform sampler2D ibl_uTabCdf;      // row = view bin, x = 0..2048: sums of the cell masses
const int ibl_kTabViewBins = 32;
const int ibl_kTabThetaBins = 32;
const int ibl_kTabPhiBins = 64;
const float ibl_kTabCosineShare = 0.1;

int ibl_tabViewBin(vec3 v) {
  float thetaV = acos(clamp(v.z, -1.0, 1.0));
  return clamp(int(thetaV / (0.5 * ibl_PI) * float(ibl_kTabViewBins)), 0, ibl_kTabViewBins - 1);
}

float ibl_tabNode(int i, int j, int row) {
  return texelFetch(ibl_uTabDensity, ivec2(i * ibl_kTabPhiBins + (j % ibl_kTabPhiBins), row), 0).r;
}

// Corner densities of cell (i, j): x = (i, j), y = (i + 1, j), z = (i, j + 1), w = (i + 1, j + 1).
vec4 ibl_tabCorners(int i, int j, int row) {
  return vec4(ibl_tabNode(i, j, row), ibl_tabNode(i + 1, j, row), ibl_tabNode(i, j + 1, row),
              ibl_tabNode(i + 1, j + 1, row));
}

// x in [0, 1] with density linear from a (at 0) to b (at 1) (pbrt-v4 SampleLinear).
float ibl_tabSampleLinear(float u, float a, float b) {
  if (u == 0.0 && a == 0.0) return 0.0;
  float x = u * (a + b) / (a + sqrt(mix(a * a, b * b, u)));
  return min(x, 0.99999994);
}

// l, v in the shading frame.
float ibl_tabPdfLocal(vec3 l, vec3 v) {
  if (l.z <= 0.0) return 0.0;
  float dt = 0.5 * ibl_PI / float(ibl_kTabThetaBins), dp = 2.0 * ibl_PI / float(ibl_kTabPhiBins);
  float phi = atan(l.y, l.x) - atan(v.y, v.x);
  phi = phi - 2.0 * ibl_PI * floor(phi / (2.0 * ibl_PI));
  int i = clamp(int(acos(clamp(l.z, -1.0, 1.0)) / dt), 0, ibl_kTabThetaBins - 1);
  int j = clamp(int(phi / dp), 0, ibl_kTabPhiBins - 1);
  float c0 = cos(float(i) * dt), c1 = cos(float(i + 1) * dt);
  float s = clamp((c0 - l.z) / (c0 - c1), 0.0, 1.0);
  float t = clamp(phi / dp - float(j), 0.0, 1.0);
  vec4 a = ibl_tabCorners(i, j, ibl_tabViewBin(v));
  float d = mix(mix(a.x, a.y, s), mix(a.z, a.w, s), t);
  return (1.0 - ibl_kTabCosineShare) * d + ibl_kTabCosineShare * l.z / ibl_PI;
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
    float c1 = texelFetch(ibl_uTabCdf, ivec2(lo + 1, row), 0).r;
    float w = clamp((ux - c0) / max(c1 - c0, 1e-30), 0.0, 1.0);  // reused: the position inside the cell
    int i = lo / ibl_kTabPhiBins, j = lo - i * ibl_kTabPhiBins;
    vec4 a = ibl_tabCorners(i, j, row);
    float s = ibl_tabSampleLinear(w, a.x + a.z, a.y + a.w);         // along theta: the marginal
    float t = ibl_tabSampleLinear(u.y, mix(a.x, a.y, s), mix(a.z, a.w, s));  // along phi, given s
    float dt = 0.5 * ibl_PI / float(ibl_kTabThetaBins), dp = 2.0 * ibl_PI / float(ibl_kTabPhiBins);
    float ct = mix(cos(float(i) * dt), cos(float(i + 1) * dt), s);
    float st = sqrt(max(0.0, 1.0 - ct * ct));
    float phi = atan(v.y, v.x) + (float(j) + t) * dp;
    l = vec3(st * cos(phi), st * sin(phi), ct);
  }
  vec3 L = normalize(l.x * X + l.y * Y + l.z * N);
  pdf = pdfBRDF(L, V, N, X, Y);
  return L;
}
