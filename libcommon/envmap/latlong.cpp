#include "envmap/latlong.hpp"

#include <algorithm>
#include <cmath>

namespace ibl::latlong {

glm::dvec3 direction(double u, double v) {
  const double theta = kPi * v, phi = 2.0 * kPi * u;
  const double st = std::sin(theta);
  return {-st * std::sin(phi), std::cos(theta), st * std::cos(phi)};
}

glm::dvec3 texelCenterDirection(int i, int j, int width, int height) {
  return direction((i + 0.5) / width, (j + 0.5) / height);
}

glm::dvec2 uvOf(const glm::dvec3& d) {
  double phi = std::atan2(-d.x, d.z);
  if (phi < 0.0) phi += 2.0 * kPi;
  // atan2 of (horizontal length, y) equals acos(y/|d|) without its loss of precision at the poles.
  const double theta = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y);
  double u = phi / (2.0 * kPi);
  if (u >= 1.0) u = 0.0;  // phi rounding up to 2 pi wraps to the seam
  return {u, theta / kPi};
}

glm::ivec2 texelOf(const glm::dvec3& d, int width, int height) {
  const glm::dvec2 uv = uvOf(d);
  const int i = std::clamp(static_cast<int>(uv.x * width), 0, width - 1);
  const int j = std::clamp(static_cast<int>(uv.y * height), 0, height - 1);
  return {i, j};
}

double texelSolidAngle(int j, int width, int height) {
  const double top = kPi * j / height, bottom = kPi * (j + 1) / height;
  return (2.0 * kPi / width) * (std::cos(top) - std::cos(bottom));
}

}  // namespace ibl::latlong
