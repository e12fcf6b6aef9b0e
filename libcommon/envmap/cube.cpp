#include "envmap/cube.hpp"

#include <algorithm>
#include <cmath>

#include "core/backed_memory.hpp"

namespace ibl {

namespace cube {

const std::array<std::string, kFaces>& faceSuffixes() {
  static const std::array<std::string, kFaces> names{"px", "nx", "py", "ny", "pz", "nz"};
  return names;
}

const std::array<std::string, kFaces>& faceNames() {
  static const std::array<std::string, kFaces> names{"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return names;
}

glm::dvec3 faceDirection(int face, double a, double b) {
  switch (face) {
    case 0:
      return {1.0, -b, -a};
    case 1:
      return {-1.0, -b, a};
    case 2:
      return {a, 1.0, b};
    case 3:
      return {a, -1.0, -b};
    case 4:
      return {a, -b, 1.0};
    default:
      return {-a, -b, -1.0};
  }
}

glm::dvec3 texelCenterDirection(int face, int i, int j, int faceSize) {
  const double a = 2.0 * (i + 0.5) / faceSize - 1.0;
  const double b = 2.0 * (j + 0.5) / faceSize - 1.0;
  return glm::normalize(faceDirection(face, a, b));
}

FaceCoord faceCoordOf(const glm::dvec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  // The inverse of faceDirection: a = sc / |ma|, b = tc / |ma| (OpenGL 4.1 table 8.18).
  if (ax >= ay && ax >= az) {
    return d.x >= 0 ? FaceCoord{0, -d.z / ax, -d.y / ax} : FaceCoord{1, d.z / ax, -d.y / ax};
  }
  if (ay >= az) {
    return d.y >= 0 ? FaceCoord{2, d.x / ay, d.z / ay} : FaceCoord{3, d.x / ay, -d.z / ay};
  }
  return d.z >= 0 ? FaceCoord{4, d.x / az, -d.y / az} : FaceCoord{5, -d.x / az, -d.y / az};
}

Texel texelOf(const glm::dvec3& d, int faceSize) {
  const FaceCoord fc = faceCoordOf(d);
  const int i = std::clamp(static_cast<int>((fc.a + 1.0) * 0.5 * faceSize), 0, faceSize - 1);
  const int j = std::clamp(static_cast<int>((fc.b + 1.0) * 0.5 * faceSize), 0, faceSize - 1);
  return {fc.face, i, j};
}

namespace {
// Integral of the solid-angle element over [0,x] x [0,y] of the face plane at distance 1.
double areaElement(double x, double y) {
  return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0));
}
}  // namespace

double texelSolidAngle(int i, int j, int faceSize) {
  const double x0 = 2.0 * i / faceSize - 1.0, x1 = 2.0 * (i + 1) / faceSize - 1.0;
  const double y0 = 2.0 * j / faceSize - 1.0, y1 = 2.0 * (j + 1) / faceSize - 1.0;
  return areaElement(x0, y0) - areaElement(x0, y1) - areaElement(x1, y0) + areaElement(x1, y1);
}

FaceSolidAngles::FaceSolidAngles(int faceSize) : corners_(static_cast<std::size_t>(faceSize) + 1) {
  terms_.resize(corners_ * corners_);
  for (std::size_t j = 0; j < corners_; ++j)
    for (std::size_t i = 0; i < corners_; ++i)
      terms_[j * corners_ + i] =
          areaElement(2.0 * static_cast<double>(i) / faceSize - 1.0, 2.0 * static_cast<double>(j) / faceSize - 1.0);
}

}  // namespace cube

CubeMap::CubeMap(int size, int channelCount) : faceSize(size), channels(channelCount) {
  // Fresh pages backed by every core, not by the zero fill's one thread (core/backed_memory).
  for (auto& f : faces) assignZeroBacked(f, static_cast<std::size_t>(size) * size * channelCount, 0);
}

}  // namespace ibl
