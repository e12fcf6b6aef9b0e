#pragma once
// The sphere's shading points on the CPU, as shaders/render/lib/frame.glsl's
// ibl_shadingPoint computes them per pixel (ortho or persp camera), for the
// convolution's draw plan (convolution_draw_plan): each object pixel's mirror
// direction and N.V. Computed in double; a pixel on the edge of the object in
// float is kept (a pixel too many only makes the plan more cautious).
#include <vector>

#include <glm/glm.hpp>

#include "render/render_settings.hpp"

namespace ibl::render {

struct ShadingPixel {
  int x = 0, y = 0;   // window coordinates: gl_FragCoord.xy - 0.5 (row 0 at the bottom)
  glm::dvec3 mirror;  // reflect(-V, N), unit
  double nv = 1;      // N.V
};

// The unit sphere's pixels under the settings' camera (not a mesh).
std::vector<ShadingPixel> sphereShadingPixels(const RenderSettings& settings);
// A mesh's pixels from its G-buffer (render/mesh_gbuffer: positions and normals, RGBA, row 0 the
// bottom): N normalised and bent toward V where N.V < 1e-3, V = +Z (ortho) or toward the camera
// (persp), as frame.glsl does.
std::vector<ShadingPixel> meshShadingPixels(const std::vector<float>& positions, const std::vector<float>& normals,
                                            int width, int height, const RenderSettings& settings);

}  // namespace ibl::render
