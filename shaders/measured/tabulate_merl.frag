// brdf-tabulate: one MERL cell per fragment (x = phi_d, readback row =
// theta_h * 90 + theta_d), the user's BRDF averaged over ibl_uSub^3 points of
// the cell, evenly spaced in index space, with phi_h = 0 (an isotropic table).
// Points with L or V below the horizon are left out; a cell with none writes -1
// (a missing entry, as in measured files). libcommon/measured/tabulate.cpp.
uniform int ibl_uSub;
uniform int ibl_uRows;  // target height (90 * 90): readback row 0 is the top
out vec4 ibl_fragColour;

void main() {
  int ip = int(gl_FragCoord.x);
  int row = ibl_uRows - 1 - int(gl_FragCoord.y);
  int ih = row / 90, id = row - ih * 90;
  vec3 sum = vec3(0.0);
  float n = 0.0;
  float sub = float(ibl_uSub);
  for (int a = 0; a < ibl_uSub; ++a)
    for (int b = 0; b < ibl_uSub; ++b)
      for (int c = 0; c < ibl_uSub; ++c) {
        float s = (float(ih) + (float(a) + 0.5) / sub) / 90.0;
        float thetaH = s * s * 0.5 * ibl_PI;
        float thetaD = (float(id) + (float(b) + 0.5) / sub) / 90.0 * 0.5 * ibl_PI;
        float phiD = (float(ip) + (float(c) + 0.5) / sub) / 180.0 * ibl_PI;
        vec3 d = vec3(sin(thetaD) * cos(phiD), sin(thetaD) * sin(phiD), cos(thetaD));
        float ct = cos(thetaH), st = sin(thetaH);
        vec3 h = vec3(st, 0.0, ct);
        vec3 l = d.x * vec3(ct, 0.0, -st) + d.y * vec3(0.0, 1.0, 0.0) + d.z * h;
        vec3 v = 2.0 * d.z * h - l;
        if (l.z <= 0.0 || v.z <= 0.0) continue;
        l = normalize(l);
        v = normalize(v);
        sum += BRDF(l, v, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
        n += 1.0;
      }
  ibl_fragColour = n > 0.0 ? vec4(sum / n, n) : vec4(-1.0, -1.0, -1.0, 0.0);
}
