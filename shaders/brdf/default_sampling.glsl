// Added when the .brdf file has no sampleBRDF: cosine-weighted hemisphere
// sampling around N (Malley's method, PBRT 4th ed. 13.6.3), pdf = cos / pi.
vec3 sampleBRDF(vec2 u, vec3 V, vec3 N, vec3 X, vec3 Y, out float pdf) {
  float r = sqrt(u.x);
  float phi = 2.0 * ibl_PI * u.y;
  float z = sqrt(max(0.0, 1.0 - u.x));
  vec3 L = normalize(r * cos(phi) * X + r * sin(phi) * Y + z * N);
  pdf = z / ibl_PI;
  return L;
}

float pdfBRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  return max(dot(L, N), 0.0) / ibl_PI;
}
