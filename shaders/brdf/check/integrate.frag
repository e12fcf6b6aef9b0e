// --check pass 3: pdfBRDF at the midpoints of the sub-cells of every bin. The
// host computes the directions in double precision (ibl_uDirections, one per
// pixel, uploaded top row first like the readback) and sums pdf * solid angle.
#include "brdf/check/common.glsl"
uniform sampler2D ibl_uDirections;
void main() {
  vec4 d = texelFetch(ibl_uDirections, ivec2(gl_FragCoord.xy), 0);
  float pdf = d.w > 0.0 ? pdfBRDF(d.xyz, ibl_uV, ibl_uN, ibl_uX, ibl_uY) : 0.0;
  ibl_fragColour = vec4(pdf, 0.0, 0.0, 0.0);
}
