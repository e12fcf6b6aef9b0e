// tests/unit/measured_gpu_test.cpp: the BRDF (a measured table's lookup) at
// world directions from two textures, in the frame of uniforms ibl_uN, ibl_uX, ibl_uY.
uniform sampler2D ibl_uL;
uniform sampler2D ibl_uV;
uniform vec3 ibl_uN;
uniform vec3 ibl_uX;
uniform vec3 ibl_uY;
out vec4 ibl_fragColour;
void main() {
  vec3 L = texelFetch(ibl_uL, ivec2(gl_FragCoord.xy), 0).xyz;
  vec3 V = texelFetch(ibl_uV, ivec2(gl_FragCoord.xy), 0).xyz;
  ibl_fragColour = vec4(BRDF(L, V, ibl_uN, ibl_uX, ibl_uY), 1.0);
}
