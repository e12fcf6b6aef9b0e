// tests/unit/gl_env_list_cursor_test.cpp: the entries render/lib/env_list.glsl's cursor gives.
// Fragment (x, y) is pixel index x and pass-local sample s = ibl_uFirst + y; it writes the
// .x of the direction-pdf texel it reads (the test stores each entry's index there).
#include "common/random.glsl"

uniform int ibl_uFirst;
uniform uint ibl_uPass;
uniform uint ibl_uSeed;
out vec4 fragColour;

uint ibl_pixelIndex() {
  return uint(gl_FragCoord.x);
}

uvec4 ibl_key(uint sampleIndex) {
  return uvec4(ibl_pixelIndex(), ibl_uPass, sampleIndex, ibl_uSeed);
}

#include "render/lib/sampler.glsl"
#include "render/lib/env_list.glsl"

void main() {
  ibl_Dimensions d = ibl_dimensions(1u, 0, ibl_uPassSamples);
  ibl_EnvListEntry e = ibl_envListEntry(ibl_envListCursor(d), ibl_uFirst + int(gl_FragCoord.y));
  fragColour = vec4(e.L.x, 0.0, 0.0, 1.0);
}
