#version 410 core
// Looks up the cube map in the direction stored at this pixel of uDirections.
uniform samplerCube uCube;
uniform sampler2D uDirections;
out vec4 fragColour;

void main() {
  vec3 d = texelFetch(uDirections, ivec2(gl_FragCoord.xy), 0).xyz;
  fragColour = texture(uCube, d);
}
