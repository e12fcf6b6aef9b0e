#version 410 core
// One draw's environment sample list (docs/env-sampling.md, "Environment sample lists"):
// texel (x, y) of the uWidth-wide list target is entry k = y * uWidth + x, an independent
// draw from envcdf's distribution with the key (k, pass, draw, seed ^ "envl"), blocks 0 and 1
// as every environment sample. Radiance and pdf are the drawn texel's own (read at its
// centre). Written: (world direction, pdfEnv) and (radiance, 0), so a
// render shader needs neither the alias table nor the cube for an environment sample.
// ibl_uListSobol: entry k is instead index ibl_uListBase + k of the render's one Owen-scrambled
// Sobol sequence (common/sobol.glsl): dimension pair 0's x the top word of the 96-bit fraction
// that walks the table in a space-filling order (env/env_walk.glsl; its low 64 bits from the
// hash of (index, seed ^ "envl", "lows")), so the sequence's stratification stays compact on
// the sphere; pair 1 the point in the texel, each pair with its own index shuffle; the
// scrambles depend on the seed only, so every draw's list is a block of the same sequence.
#include "common/random.glsl"
#include "common/sobol.glsl"
#include "env/env_sampling.glsl"
#include "env/env_walk.glsl"

uniform samplerCube ibl_uEnvCube;  // radiance, and the texel's table probability in alpha
uniform mat3 ibl_uEnvToWorld;      // R = Rx(theta) Ry(phi)
uniform int ibl_uListWidth;
uniform uint ibl_uListPass;
uniform uint ibl_uListDraw;  // the draw's first iteration: a draw's own key within its pass
uniform uint ibl_uListSeed;  // the render's seed, already xor "envl"
uniform bool ibl_uListSobol;
uniform uint ibl_uListBase;  // sobol: the sequence index of entry 0
layout(location = 0) out vec4 ibl_outDirectionPdf;
layout(location = 1) out vec4 ibl_outRadiance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint k = uint(p.y) * uint(ibl_uListWidth) + uint(p.x);
  vec3 d;
  vec4 t;
  if (ibl_uListSobol) {
    uint q = ibl_uListBase + k;
    uvec2 a = ibl_sobolOwen2(q, ibl_pcg4d(uvec4(0u, 0u, ibl_uListSeed, 0x736f626cu)).xyz);  // "sobl"
    uvec2 b = ibl_sobolOwen2(q, ibl_pcg4d(uvec4(1u, 0u, ibl_uListSeed, 0x736f626cu)).xyz);
    vec2 u = vec2(ibl_unitFloat(b.x), ibl_unitFloat(b.y));
    ivec3 texel;
    vec2 ab = vec2(0.0);
    if (ibl_uEnvUniform) {
      texel = ivec3(0, 0, -1);
      d = ibl_envUniformDirection(u);
    } else {
      uvec4 low = ibl_pcg4d(uvec4(q, 0u, ibl_uListSeed, 0x6c6f7773u));  // "lows"
      texel = ibl_envTexelOfIndex(ibl_envWalkTexel(uvec3(a.x, low.x, low.y)));
      d = ibl_envTexelDirection(texel, u, ab);
    }
    // The radiance and probability of the texel drawn, never of a neighbour the sampled point
    // rounds onto (the uniform fallback has no texel: its pdf is constant).
    t = ibl_envDrawnRadiancePdf(ibl_uEnvCube, d, texel, ab);
  } else {
    d = ibl_drawEnvSample(ibl_uEnvCube, uvec4(k, ibl_uListPass, ibl_uListDraw, ibl_uListSeed), 0u, t);
  }
  ibl_outDirectionPdf = vec4(ibl_uEnvToWorld * d, t.a);
  ibl_outRadiance = vec4(t.rgb, 0.0);
}
