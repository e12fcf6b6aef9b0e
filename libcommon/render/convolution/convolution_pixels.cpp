#include "render/convolution/convolution_pixels.hpp"

#include <algorithm>
#include <cmath>

#include "render/render_program.hpp"

namespace ibl::render {

namespace {

// What frame.glsl rejects by a float test is kept here within this margin.
constexpr double kEdgeMargin = 1e-5;

ShadingPixel pixelOf(int x, int y, const glm::dvec3& n, const glm::dvec3& v) {
  ShadingPixel p;
  p.x = x;
  p.y = y;
  p.nv = glm::dot(n, v);
  p.mirror = glm::normalize(2 * p.nv * n - v);
  return p;
}

}  // namespace

std::vector<ShadingPixel> sphereShadingPixels(const RenderSettings& s) {
  std::vector<ShadingPixel> pixels;
  const double aspect = static_cast<double>(s.width) / s.height;
  const glm::dvec2 half(kHalfHeight * aspect, kHalfHeight);
  const bool persp = s.camera == Camera::Persp;
  const double d = cameraDistance(s);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      // ibl_imagePoint: (gl_FragCoord.xy / resolution * 2 - 1) * half extent, at the pixel centre.
      const glm::dvec2 p = (glm::dvec2((x + 0.5) / s.width, (y + 0.5) / s.height) * 2.0 - 1.0) * half;
      if (!persp) {
        const double r2 = glm::dot(p, p);
        if (r2 >= 1 + kEdgeMargin) continue;
        pixels.push_back(pixelOf(x, y, glm::dvec3(p, std::sqrt(std::max(0.0, 1 - r2))), glm::dvec3(0, 0, 1)));
        continue;
      }
      const glm::dvec3 o(0, 0, d), dir = glm::normalize(glm::dvec3(p, -d));
      const double b = glm::dot(o, dir), disc = b * b - (glm::dot(o, o) - 1);
      if (disc <= -kEdgeMargin) continue;
      const glm::dvec3 n = glm::normalize(o + (-b - std::sqrt(std::max(0.0, disc))) * dir);
      if (glm::dot(n, -dir) <= -kEdgeMargin) continue;
      pixels.push_back(pixelOf(x, y, n, -dir));
    }
  return pixels;
}

std::vector<ShadingPixel> meshShadingPixels(const std::vector<float>& positions, const std::vector<float>& normals,
                                            int width, int height, const RenderSettings& s) {
  std::vector<ShadingPixel> pixels;
  const double d = cameraDistance(s);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
      if (positions[i + 3] == 0) continue;
      const glm::dvec3 p(positions[i], positions[i + 1], positions[i + 2]);
      const glm::dvec3 v = s.camera == Camera::Persp ? glm::normalize(glm::dvec3(0, 0, d) - p) : glm::dvec3(0, 0, 1);
      glm::dvec3 n(normals[i], normals[i + 1], normals[i + 2]);
      if (!(glm::length(n) > 0)) continue;  // the shader's N would be NaN: every test false, no sub-cells
      n = glm::normalize(n);
      const double nv = glm::dot(n, v);
      if (nv < 1e-3) n = glm::normalize(n + (1e-3 - nv) * v);
      pixels.push_back(pixelOf(x, y, n, v));
    }
  return pixels;
}

}  // namespace ibl::render
