// Links the BRDF library alone, so brdf-compile catches a missing or
// mistyped BRDF, sampleBRDF or pdfBRDF even before any render mode exists.
out vec4 ibl_fragColour;
void main() {
  vec3 N = vec3(0.0, 0.0, 1.0), X = vec3(1.0, 0.0, 0.0), Y = vec3(0.0, 1.0, 0.0);
  vec3 V = normalize(vec3(0.3, 0.2, 1.0));
  float pdf;
  vec3 L = sampleBRDF(gl_FragCoord.xy * 0.001, V, N, X, Y, pdf);
  vec3 f = BRDF(L, V, N, X, Y);
#ifdef IBL_BRDF_HAS_PDF
  pdf += pdfBRDF(L, V, N, X, Y);
#endif
  ibl_fragColour = vec4(f, pdf);
}
