#version 410 core
// tests/unit/gl_sobol_test.cpp: pixel (x, row) of a uWidth-wide target (row 0 at the top) is
// index i = row * uWidth + x. uOutput 0: the unscrambled Sobol pair of i; 1: the shuffled,
// scrambled pair with uSeeds; 2: (owenScramble(i, uSeeds.x), owenScramble(hash of i, uSeeds.y)).
// Each 32-bit value leaves as two exact 16-bit halves, so the floats carry it bit for bit.
#include "common/random.glsl"
#include "common/sobol.glsl"

uniform int uWidth;
uniform int uHeight;
uniform int uOutput;
uniform uvec3 uSeeds;
out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint i = uint(uHeight - 1 - p.y) * uint(uWidth) + uint(p.x);
  uvec2 v;
  if (uOutput == 0)
    v = ibl_sobol2(i);
  else if (uOutput == 1)
    v = ibl_sobolOwen2(i, uSeeds);
  else
    v = uvec2(ibl_owenScramble(i, uSeeds.x), ibl_owenScramble(ibl_pcg4d(uvec4(i)).x, uSeeds.y));
  fragColour = vec4(float(v.x >> 16u), float(v.x & 0xffffu), float(v.y >> 16u), float(v.y & 0xffffu));
}
