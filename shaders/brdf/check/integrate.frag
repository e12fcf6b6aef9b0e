// --check pass 3: the integral of pdfBRDF over each bin on the sphere. A bin is
// (theta0, theta1, phi0, phi1) around N, one texel of ibl_uBins (from the host);
// each pixel is one midpoint sub-cell of one bin and writes
// (pdf * solid angle of the sub-cell, bin index, pdf).
#include "brdf/check/common.glsl"
uniform sampler2D ibl_uBins;
uniform int ibl_uBinCount;
uniform int ibl_uSubTheta;
uniform int ibl_uSubPhi;
void main() {
  int k = ibl_sampleIndex();
  int perBin = ibl_uSubTheta * ibl_uSubPhi;
  int bin = k / perBin, sub = k - bin * perBin;
  if (bin >= ibl_uBinCount) {
    ibl_fragColour = vec4(0.0, -1.0, 0.0, 0.0);
    return;
  }
  vec4 cell = texelFetch(ibl_uBins, ivec2(bin, 0), 0);
  int a = sub / ibl_uSubPhi, b = sub - a * ibl_uSubPhi;
  float ta = cell.x + (cell.y - cell.x) * float(a) / float(ibl_uSubTheta);
  float tb = cell.x + (cell.y - cell.x) * float(a + 1) / float(ibl_uSubTheta);
  float dphi = (cell.w - cell.z) / float(ibl_uSubPhi);
  float phi = cell.z + dphi * (float(b) + 0.5);
  // A midpoint in cos(theta) keeps the sub-cell's solid angle exact:
  // cos ta - cos tb = 2 sin((ta + tb) / 2) sin((tb - ta) / 2), fine for tiny angles.
  float dcos = 2.0 * sin(0.5 * (ta + tb)) * sin(0.5 * (tb - ta));
  float ca = cos(ta), sa = sin(ta);
  float c = ca - 0.5 * dcos;
  // sin of the midpoint from sin(ta) (not sqrt(1 - c^2), which loses tiny angles).
  float s = sqrt(max(0.0, sa * sa + dcos * (ca - 0.25 * dcos)));
  vec3 L = normalize(c * ibl_uN + s * (cos(phi) * ibl_uX + sin(phi) * ibl_uY));
  float pdf = pdfBRDF(L, ibl_uV, ibl_uN, ibl_uX, ibl_uY);
  ibl_fragColour = vec4(pdf * dcos * dphi, float(bin), pdf, 0.0);
}
