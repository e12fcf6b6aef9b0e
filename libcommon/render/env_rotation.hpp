#pragma once
// CONVENTIONS' environment rotation: L'(w) = L(R^-1 w) with R = Rx(theta) Ry(phi),
// --theta about world +X and --phi about world +Y, in degrees.
#include <glm/glm.hpp>

namespace ibl::render {

// R: takes a direction of the unrotated map to the world.
glm::dmat3 envToWorld(double thetaDeg, double phiDeg);

}  // namespace ibl::render
