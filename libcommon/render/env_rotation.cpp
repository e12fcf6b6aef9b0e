#include "render/env_rotation.hpp"

#include <cmath>

namespace ibl::render {

glm::dmat3 envToWorld(double thetaDeg, double phiDeg) {
  const double t = thetaDeg * M_PI / 180.0, p = phiDeg * M_PI / 180.0;
  // glm is column-major: m[column][row].
  glm::dmat3 rx(1.0), ry(1.0);
  rx[1][1] = std::cos(t);
  rx[1][2] = std::sin(t);
  rx[2][1] = -std::sin(t);
  rx[2][2] = std::cos(t);
  ry[0][0] = std::cos(p);
  ry[0][2] = -std::sin(p);
  ry[2][0] = std::sin(p);
  ry[2][2] = std::cos(p);
  return rx * ry;
}

}  // namespace ibl::render
