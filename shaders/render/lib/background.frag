// Background pixels (no samples): the rotated environment along the view ray
// (ortho: from a pinhole one unit behind the image plane); object pixels are 0.
// No #version: the program starts with the camera's #define (render_program.cpp).
// brdf-render composites this where the accumulation counted no sample.
#include "render/lib/frame.glsl"
out vec4 ibl_fragColour;
void main() {
  ibl_Shading s;
  if (ibl_shadingPoint(s)) {
    ibl_fragColour = vec4(0.0);
    return;
  }
  ibl_fragColour = vec4(ibl_worldRadiance(ibl_viewRay()), 1.0);
}
