// --check pass 3: the integral of pdfBRDF over each bin on the sphere. Bins
// are rings of angle theta around ibl_uAxis (N), cut into sectors in phi (edges from
// the host); each pixel is one midpoint sub-cell of one bin and writes
// (pdf * solid angle of the sub-cell, bin index).
#include "brdf/check/common.glsl"
const int IBL_MAX_RINGS = 20;
const int IBL_MAX_SECTORS = 16;
uniform vec3 ibl_uAxis;
uniform vec3 ibl_uT1;
uniform vec3 ibl_uT2;
uniform float ibl_uThetaEdges[IBL_MAX_RINGS + 1];
uniform float ibl_uPhiEdges[IBL_MAX_RINGS * (IBL_MAX_SECTORS + 1)];
uniform int ibl_uRings;
uniform int ibl_uSectors;
uniform int ibl_uSubTheta;
uniform int ibl_uSubPhi;
void main() {
  int k = ibl_sampleIndex();
  int perBin = ibl_uSubTheta * ibl_uSubPhi;
  int bin = k / perBin, sub = k - bin * perBin;
  int ring = bin / ibl_uSectors, sector = bin - ring * ibl_uSectors;
  if (ring >= ibl_uRings) {
    ibl_fragColour = vec4(0.0, -1.0, 0.0, 0.0);
    return;
  }
  int a = sub / ibl_uSubPhi, b = sub - a * ibl_uSubPhi;
  float t0 = ibl_uThetaEdges[ring], t1 = ibl_uThetaEdges[ring + 1];
  float ta = t0 + (t1 - t0) * float(a) / float(ibl_uSubTheta);
  float tb = t0 + (t1 - t0) * float(a + 1) / float(ibl_uSubTheta);
  int e = ring * (IBL_MAX_SECTORS + 1) + sector;
  float p0 = ibl_uPhiEdges[e], p1 = ibl_uPhiEdges[e + 1];
  float dphi = (p1 - p0) / float(ibl_uSubPhi);
  float phi = p0 + dphi * (float(b) + 0.5);
  // A midpoint in cos(theta) keeps the sub-cell's solid angle exact:
  // cos ta - cos tb = 2 sin((ta + tb) / 2) sin((tb - ta) / 2), fine for tiny angles.
  float dcos = 2.0 * sin(0.5 * (ta + tb)) * sin(0.5 * (tb - ta));
  float ca = cos(ta), sa = sin(ta);
  float c = ca - 0.5 * dcos;
  // sin of the midpoint from sin(ta) (not sqrt(1 - c^2), which loses tiny angles).
  float s = sqrt(max(0.0, sa * sa + dcos * (ca - 0.25 * dcos)));
  vec3 L = normalize(c * ibl_uAxis + s * (cos(phi) * ibl_uT1 + sin(phi) * ibl_uT2));
  float pdf = pdfBRDF(L, ibl_uV, ibl_uN, ibl_uX, ibl_uY);
  ibl_fragColour = vec4(pdf * dcos * dphi, float(bin), pdf, 0.0);
}
