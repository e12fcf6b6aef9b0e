// The lobe probe of the convolution's definition auto
// (libcommon/render/convolution/lobe_probe.cpp): one sampleBRDF draw per fragment on a
// stratified grid, N = +Z, X = +X, Y = +Y, V = ibl_uProbeView. With g = Y(f_r) N.L,
// each fragment writes (g / pdf, g^2 / pdf, L.x, L.y), L.z > 0 where g > 0:
// the means of the first two estimate the integrals of g and of g^2, whose ratio
// (int g)^2 / int g^2 is the lobe's effective solid angle; L weighted by them
// gives the lobe's narrowest spread and how far from the mirror direction it reaches.
uniform ivec2 ibl_uProbeGrid;
uniform vec3 ibl_uProbeView;
out vec4 ibl_fragOut;
void main() {
  vec2 u = (floor(gl_FragCoord.xy) + 0.5) / vec2(ibl_uProbeGrid);
  vec3 N = vec3(0.0, 0.0, 1.0), X = vec3(1.0, 0.0, 0.0), Y = vec3(0.0, 1.0, 0.0);
  float pdf = 0.0;
  vec3 L = sampleBRDF(u, ibl_uProbeView, N, X, Y, pdf);
  float g = 0.0;
  if (pdf > 0.0 && L.z > 0.0) g = dot(BRDF(L, ibl_uProbeView, N, X, Y), vec3(0.2126, 0.7152, 0.0722)) * L.z;
  float w = pdf > 0.0 ? g / pdf : 0.0;
  float w2 = w * g;
  if (isnan(w2) || isinf(w2) || isnan(w) || isinf(w)) {
    w = 0.0;
    w2 = 0.0;
  }
  vec3 l = w > 0.0 ? normalize(L) : vec3(0.0);
  ibl_fragOut = vec4(w, w2, l.x, l.y);
}
