// An MIT CSAIL anisotropic table as the BRDF (libcommon/measured/mit_table.hpp;
// the CPU reference mitCellOf takes the same steps). Nearest cell.
// IBL_MIT_DIMS (defined before this file): bins of theta_in, theta_out, phi_diff, phi_in.
// ibl_uMitTable: RGB32F, x = phi_in, y = phi_diff, z = theta_in * bins(theta_out) + theta_out.
uniform sampler3D ibl_uMitTable;

float ibl_mitWrap(float a) {
  return a < 0.0 ? a + 2.0 * ibl_PI : a;
}

vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  ivec4 d = IBL_MIT_DIMS;
  vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
  vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
  if (l.z < 0.0 || v.z < 0.0) return vec3(0.0);
  float thetaIn = acos(clamp(l.z, 0.0, 1.0)), thetaOut = acos(clamp(v.z, 0.0, 1.0));
  // Azimuths as BRDF Explorer measures them for these files: from -X toward -Y.
  float phiIn = atan(-l.y, -l.x), phiOut = atan(-v.y, -v.x);
  float phiDiff = ibl_mitWrap(phiOut - phiIn);
  int ti = clamp(int(thetaIn * float(d.x) * 2.0 / ibl_PI), 0, d.x - 1);
  int to = clamp(int(thetaOut * float(d.y) * 2.0 / ibl_PI), 0, d.y - 1);
  int pd = clamp(int(phiDiff * float(d.z) / (2.0 * ibl_PI)), 0, d.z - 1);
  int pi = clamp(int(ibl_mitWrap(phiIn) * float(d.w) / (2.0 * ibl_PI)), 0, d.w - 1);
  return texelFetch(ibl_uMitTable, ivec3(pi, pd, ti * d.y + to), 0).rgb;
}
