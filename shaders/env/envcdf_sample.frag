#version 410 core
// envcdf sample and the GL sampling tests: pixel (x, row) of a uWidth-wide
// target (row 0 at the top) is sample s = row * uWidth + x, drawn with key
// (0, 0, s, uSeed): block 0 gives the texel bits, block 1 the in-texel position.
// uOutput 0 writes (direction, pdf), 1 writes (face, i, j, ibl_pdfEnv(direction)).
#include "common/random.glsl"
#include "env/env_sampling.glsl"

uniform uint uSeed;
uniform int uOutput;
uniform int uWidth;
uniform int uHeight;
out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint s = uint(uHeight - 1 - p.y) * uint(uWidth) + uint(p.x);
  uvec4 key = uvec4(0u, 0u, s, uSeed);
  uvec4 pos = ibl_randomBlock(key, 1u);
  ibl_EnvSample e = ibl_sampleEnv(ibl_randomBlock(key, 0u), ibl_unit2(pos));
  if (uOutput == 0)
    fragColour = vec4(e.direction, e.pdf);
  else
    fragColour = vec4(float(e.face), vec2(e.texel), ibl_pdfEnv(e.direction));
}
