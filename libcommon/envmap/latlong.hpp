#pragma once
// Lat-long (equirectangular) conventions, exactly as docs/conventions.md states:
// W = 2H, pixel (i, j) with j = 0 the top row, texel centres at (i+.5)/W, (j+.5)/H,
// theta = pi v (0 at +Y), phi = 2 pi u, d = (-sin t sin p, cos t, sin t cos p).
#include <glm/glm.hpp>

namespace ibl::latlong {

constexpr double kPi = 3.14159265358979323846;

// Unit direction for continuous image coordinates (u, v) in [0,1]^2.
glm::dvec3 direction(double u, double v);
// Centre direction of pixel (i, j) of a W x H map.
glm::dvec3 texelCenterDirection(int i, int j, int width, int height);
// (u, v) of a direction (any length > 0); u in [0, 1), v in [0, 1].
glm::dvec2 uvOf(const glm::dvec3& d);
// The pixel containing a direction.
glm::ivec2 texelOf(const glm::dvec3& d, int width, int height);
// Exact solid angle of any texel in row j: (2 pi / W)(cos theta_top - cos theta_bottom).
double texelSolidAngle(int j, int width, int height);

}  // namespace ibl::latlong
