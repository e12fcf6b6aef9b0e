// One sample of either technique of mis (shaders/render/mis.frag and its probe,
// mis_probe.frag), before any weight: the BRDF times the radiance toward L, the
// cosine, and both techniques' densities at L. Needs env_sampling.glsl and env_list.glsl.
struct ibl_MisSample {
  vec3 fL;       // BRDF x radiance toward L; 0 below the horizon (not evaluated there)
  float cosine;  // dot(N, L): <= 0 gives nothing
  float pEnv;    // pdfEnv(L) (0 when not evaluated)
  float pBrdf;   // pdfBRDF(L) (0 when not evaluated)
  bool drawn;    // false: the BRDF sampler gave no direction (its pdf 0)
};

// pdfBRDF where it is a density: a negative or NaN value (a formula used outside the
// hemisphere it was written for) is the 0 of a direction the sampler never draws.
float ibl_pdfBrdfOrZero(vec3 L, ibl_Shading s) {
  float p = pdfBRDF(L, s.V, s.N, s.X, s.Y);
  return p > 0.0 ? p : 0.0;
}

// An environment sample from list entry e. wantBrdfPdf: evaluate pdfBRDF; belowToo: also below
// the horizon and for an entry of pdf 0 (the control variates need every sample's densities).
ibl_MisSample ibl_misEnvSample(ibl_EnvListEntry e, ibl_Shading s, bool wantBrdfPdf, bool belowToo) {
  ibl_MisSample m;
  m.drawn = true;
  m.cosine = dot(s.N, e.L);
  m.pEnv = e.pdf;
  m.pBrdf = 0.0;
  m.fL = vec3(0.0);
  bool contributes = m.cosine > 0.0 && e.pdf > 0.0;
  if (wantBrdfPdf && (contributes || belowToo))
    m.pBrdf = belowToo ? ibl_pdfBrdfOrZero(e.L, s) : pdfBRDF(e.L, s.V, s.N, s.X, s.Y);
  if (contributes) m.fL = BRDF(e.L, s.V, s.N, s.X, s.Y) * e.radiance;
  return m;
}

// A BRDF sample for the point u; its pdfEnv from the radiance cube's alpha (the texel's
// probability). belowToo: pdfEnv also for a direction below the horizon.
ibl_MisSample ibl_misBrdfSample(vec2 u, ibl_Shading s, bool belowToo) {
  ibl_MisSample m;
  m.pBrdf = 0.0;
  vec3 L = sampleBRDF(u, s.V, s.N, s.X, s.Y, m.pBrdf);
  m.drawn = m.pBrdf > 0.0;
  m.cosine = dot(s.N, L);
  m.pEnv = 0.0;
  m.fL = vec3(0.0);
  if (m.drawn && (m.cosine > 0.0 || belowToo)) {
    vec3 d = ibl_worldToMap(L);
    vec4 t = textureLod(ibl_uEnvCube, d, 0.0);
    m.pEnv = ibl_pdfEnvOfTexel(t.a, d);
    if (m.cosine > 0.0) m.fL = BRDF(L, s.V, s.N, s.X, s.Y) * t.rgb;
  }
  return m;
}

// The integrand f_r L cos of the sample (0 below the horizon).
vec3 ibl_misIntegrand(ibl_MisSample m) {
  return m.cosine > 0.0 ? m.fL * m.cosine : vec3(0.0);
}
