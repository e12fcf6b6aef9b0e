// A MERL isotropic table as the BRDF (libcommon/measured/measured_brdf.cpp
// assembles it after brdf/prelude.glsl). The same steps, in float, as the CPU
// reference libcommon/measured/merl_lookup.cpp; nearest cell, no interpolation.
// ibl_uMerlTable: RGB32F, x = phi_d (180), y = theta_d (90), z = theta_h (90), f_r in 1/sr.
uniform sampler3D ibl_uMerlTable;

// The cell of (L, V) in the shading frame, or x = -1 when either is below the horizon.
ivec3 ibl_merlCell(vec3 l, vec3 v) {
  if (l.z <= 0.0 || v.z <= 0.0) return ivec3(-1);
  vec3 h = (l + v) / length(l + v);
  float thetaH = acos(clamp(h.z, -1.0, 1.0));
  float phiH = atan(h.y, h.x);
  float ct = cos(thetaH), st = sin(thetaH), cp = cos(phiH), sp = sin(phiH);
  // D from L and from V (-D in x, y): halves of the differences, so that (V, L) finds the cell of (L, V).
  vec3 t = vec3(ct * cp, ct * sp, -st), b = vec3(-sp, cp, 0.0);
  float dx = 0.5 * (dot(l, t) - dot(v, t));
  float dy = 0.5 * (dot(l, b) - dot(v, b));
  float dz = 0.5 * (dot(l, h) + dot(v, h));
  float thetaD = acos(clamp(dz, -1.0, 1.0));
  float phiD = atan(dy, dx);
  if (phiD < 0.0) phiD += ibl_PI;
  int ih = clamp(int(sqrt(thetaH / (0.5 * ibl_PI)) * 90.0), 0, 89);
  int id = clamp(int(thetaD / (0.5 * ibl_PI) * 90.0), 0, 89);
  int ip = clamp(int(phiD / ibl_PI * 180.0), 0, 179);
  return ivec3(ip, id, ih);
}

vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
  vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
  ivec3 c = ibl_merlCell(l, v);
  if (c.x < 0) return vec3(0.0);
  return texelFetch(ibl_uMerlTable, c, 0).rgb;
}
