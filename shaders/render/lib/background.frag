#version 410 core
// Background pixels (no samples): the rotated environment seen through the image
// plane from a pinhole one unit behind it, direction normalize(x, y, -1); object
// pixels are 0. brdf-render composites this where the accumulation counted no sample.
#include "render/lib/frame.glsl"
out vec4 ibl_fragColour;
void main() {
  ibl_Shading s;
  if (ibl_shadingPoint(s)) {
    ibl_fragColour = vec4(0.0);
    return;
  }
  ibl_fragColour = vec4(ibl_worldRadiance(normalize(vec3(ibl_imagePoint(), -1.0))), 1.0);
}
