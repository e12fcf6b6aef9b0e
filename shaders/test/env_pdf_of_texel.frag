#version 410 core
// For the direction at this pixel of uDirections: (ibl_pdfEnvOfTexel from the radiance
// cube's alpha, ibl_pdfEnv from the table, radiance luminance, 1).
#include "env/env_sampling.glsl"
uniform samplerCube uCube;
uniform sampler2D uDirections;
out vec4 fragColour;

void main() {
  vec3 d = normalize(texelFetch(uDirections, ivec2(gl_FragCoord.xy), 0).xyz);
  vec4 t = textureLod(uCube, d, 0.0);
  fragColour = vec4(ibl_pdfEnvOfTexel(t.a, d), ibl_pdfEnv(d), dot(t.rgb, vec3(0.2126, 0.7152, 0.0722)), 1.0);
}
