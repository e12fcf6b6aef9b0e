#include "mesh/scene_mesh.hpp"

#include <cmath>

#include "mesh/obj_mesh.hpp"

namespace ibl::mesh {

TriangleMesh builtInPlane() {
  TriangleMesh m;
  const glm::vec3 corners[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  for (const int k : {0, 1, 2, 0, 2, 3}) {
    m.positions.push_back(corners[k]);
    m.normals.emplace_back(0, 0, 1);
    m.tangents.emplace_back(1, 0, 0, 1);
  }
  m.tangentsFromUvs = true;
  return m;
}

void normaliseToUnitSphere(TriangleMesh& m) {
  glm::dvec3 lo(m.positions[0]), hi(m.positions[0]);
  for (const auto& p : m.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  double radius = 0;
  for (const auto& p : m.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
  for (auto& p : m.positions) p = glm::vec3((glm::dvec3(p) - centre) / radius);
}

void tiltAboutX(TriangleMesh& m, double degrees) {
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  const auto rotate = [&](glm::vec3 v) {
    return glm::vec3(v.x, static_cast<float>(c * v.y - s * v.z), static_cast<float>(s * v.y + c * v.z));
  };
  for (auto& p : m.positions) p = rotate(p);
  for (auto& n : m.normals) n = rotate(n);
  for (auto& t : m.tangents) t = glm::vec4(rotate(glm::vec3(t)), t.w);
}

TriangleMesh loadSceneMesh(const std::string& meshOption, double tiltDegrees) {
  TriangleMesh m = meshOption == "plane" ? builtInPlane() : loadObjFile(meshOption);
  normaliseToUnitSphere(m);
  if (tiltDegrees != 0) tiltAboutX(m, tiltDegrees);
  return m;
}

}  // namespace ibl::mesh
