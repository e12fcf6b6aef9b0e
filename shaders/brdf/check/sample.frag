// --check pass 2: sampleBRDF. ibl_uStage 0 writes (L, pdf returned by the
// sampler); stage 1 writes (pdfBRDF(L), f(L) cos / pdf) for the same L.
#include "brdf/check/common.glsl"
uniform int ibl_uStage;
void main() {
  vec2 u = ibl_checkRandom().xy;
  float pdf = 0.0;
  vec3 L = sampleBRDF(u, ibl_uV, ibl_uN, ibl_uX, ibl_uY, pdf);
  if (ibl_uStage == 0) {
    ibl_fragColour = vec4(L, pdf);
    return;
  }
  float pdfEval = pdfBRDF(L, ibl_uV, ibl_uN, ibl_uX, ibl_uY);
  vec3 f = BRDF(L, ibl_uV, ibl_uN, ibl_uX, ibl_uY);
  vec3 w = pdf > 0.0 ? f * max(dot(L, ibl_uN), 0.0) / pdf : vec3(0.0);
  ibl_fragColour = vec4(pdfEval, w);
}
