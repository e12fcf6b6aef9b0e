// brdf-tabulate into the MIT anisotropic layout: one cell per fragment
// (x = phi_in + bins(phi_in) * phi_diff, readback row + ibl_uFirstRow =
// theta_in * bins(theta_out) + theta_out), the BRDF averaged over ibl_uSub^4
// points of the cell evenly spaced in its angles, in the azimuth convention of
// shaders/measured/mit.glsl (every point of a cell is above the horizon).
uniform int ibl_uSub;
uniform int ibl_uRows;      // this band's height: readback row 0 is the top
uniform int ibl_uFirstRow;  // the band's first row of the table
uniform ivec4 ibl_uDims;    // theta_in, theta_out, phi_diff, phi_in
out vec4 ibl_fragColour;

vec3 ibl_mitDirection(float theta, float phi) {
  return vec3(-sin(theta) * cos(phi), -sin(theta) * sin(phi), cos(theta));
}

void main() {
  ivec4 d = ibl_uDims;
  int x = int(gl_FragCoord.x), row = ibl_uFirstRow + ibl_uRows - 1 - int(gl_FragCoord.y);
  int pi = x % d.w, pd = x / d.w, ti = row / d.y, to = row - ti * d.y;
  vec3 sum = vec3(0.0);
  float n = 0.0, s = float(ibl_uSub);
  for (int a = 0; a < ibl_uSub; ++a)
    for (int b = 0; b < ibl_uSub; ++b)
      for (int c = 0; c < ibl_uSub; ++c)
        for (int e = 0; e < ibl_uSub; ++e) {
          float thetaIn = (float(ti) + (float(a) + 0.5) / s) / float(d.x) * 0.5 * ibl_PI;
          float thetaOut = (float(to) + (float(b) + 0.5) / s) / float(d.y) * 0.5 * ibl_PI;
          float phiDiff = (float(pd) + (float(c) + 0.5) / s) / float(d.z) * 2.0 * ibl_PI;
          float phiIn = (float(pi) + (float(e) + 0.5) / s) / float(d.w) * 2.0 * ibl_PI;
          vec3 l = ibl_mitDirection(thetaIn, phiIn), v = ibl_mitDirection(thetaOut, phiIn + phiDiff);
          sum += BRDF(l, v, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
          n += 1.0;
        }
  ibl_fragColour = vec4(sum / n, n);
}
