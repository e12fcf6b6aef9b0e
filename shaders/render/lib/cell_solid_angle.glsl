// Solid angle of the face-coordinate square of width h centred at (a, b) on the plane z = 1, to
// float rounding at any size the convolution makes (h <= 1: K >= 2 at F = 1;
// docs/convolution-accuracy.md). The corner formula's four atan2 terms cancel in float for a
// small cell (relative error ~ ulp / cell area), and 2x2 Gauss-Legendre is off by 6e-5 at 8 cells
// per face side. So the square is split into two triangles, each taken by Van Oosterom and
// Strackee's tan(Omega / 2) = |P.(Q x R)| / D over its unnormalised corners P, Q, R: the triple
// product is h^2 exactly (the edges are h by construction, not by subtracting corners), and
// D = |P||Q||R| + (P.Q)|R| + (Q.R)|P| + (R.P)|Q| a sum of positive terms (a corner pair's dot is
// >= 1/2 for cells up to half a face). The two tangents are added by tan(x + y) (no cancellation:
// D_lower D_upper >> h^4), then atan by one half-angle step, atan z = 2 atan(z / (1 + sqrt(1 + z^2))),
// to under 0.14, and the series to z^9 (under 1e-9): llvmpipe's atan is off by 2e-5 relative at
// small z. Written out: no loop for the driver's loop limit to count.
float ibl_cellSolidAngle(float a, float b, float h) {
  float o = 0.5 * h;
  vec3 p00 = vec3(a - o, b - o, 1.0), p10 = vec3(a + o, b - o, 1.0);
  vec3 p11 = vec3(a + o, b + o, 1.0), p01 = vec3(a - o, b + o, 1.0);
  float l00 = length(p00), l10 = length(p10), l11 = length(p11), l01 = length(p01);
  float d0011 = dot(p00, p11);
  float lower = l00 * l10 * l11 + dot(p00, p10) * l11 + dot(p10, p11) * l00 + d0011 * l10;
  float upper = l00 * l11 * l01 + d0011 * l01 + dot(p11, p01) * l00 + dot(p01, p00) * l11;
  float t = h * h;
  float z = t * (lower + upper) / (lower * upper - t * t);  // tan(Omega / 2)
  z = z / (1.0 + sqrt(1.0 + z * z));                         // tan(Omega / 4)
  float z2 = z * z;
  return 4.0 * z * (1.0 - z2 * (1.0 / 3.0 - z2 * (0.2 - z2 * (1.0 / 7.0 - z2 * (1.0 / 9.0)))));
}
