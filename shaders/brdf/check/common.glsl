// Uniforms shared by the --check passes (libcommon/brdf/check.cpp): the shading
// frame, the view direction, and the counter of the random numbers.
#include "brdf/ibl_random.glsl"
uniform vec3 ibl_uN;
uniform vec3 ibl_uX;
uniform vec3 ibl_uY;
uniform vec3 ibl_uV;
uniform int ibl_uWidth;   // render target width: pixel -> sample index
uniform uint ibl_uSeed;   // differs per pass and per case
out vec4 ibl_fragColour;

int ibl_sampleIndex() {
  return int(gl_FragCoord.y) * ibl_uWidth + int(gl_FragCoord.x);
}

vec4 ibl_checkRandom() {
  return ibl_random4(uvec4(uvec2(gl_FragCoord.xy), ibl_uSeed, 0x9e3779b9u));
}
