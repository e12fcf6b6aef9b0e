#version 410 core
// tests/unit/env_walk_test.cpp: pixel (x, row) of a uWidth-wide target (row 0 at the top) is
// case i = row * uWidth + x: the texel ibl_envWalkTexel picks for the 96-bit v = pcg4d(i, uSeed)
// (case 0: v = 0, case 1: v = 2^96 - 1, cases 2 .. 2 + uBoundaries: v of uBoundary texel
// i - 2, given as three words), as two exact 16-bit halves.
#include "common/random.glsl"
#include "env/env_walk.glsl"

uniform int uWidth;
uniform int uHeight;
uniform uint uSeed;
uniform usampler2D uBoundaries;  // (v top, v mid, v low, 0) per boundary case
uniform int uBoundaryCount;
out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint i = uint(uHeight - 1 - p.y) * uint(uWidth) + uint(p.x);
  uvec3 v = ibl_pcg4d(uvec4(i, uSeed, 0x77616c6bu, 0u)).xyz;  // "walk"
  if (i == 0u) v = uvec3(0u);
  if (i == 1u) v = uvec3(0xffffffffu);
  if (i >= 2u && i < 2u + uint(uBoundaryCount)) v = texelFetch(uBoundaries, ivec2(int(i) - 2, 0), 0).xyz;
  uint k = ibl_envWalkTexel(v);
  fragColour = vec4(float(k >> 16u), float(k & 0xffffu), 0.0, 1.0);
}
