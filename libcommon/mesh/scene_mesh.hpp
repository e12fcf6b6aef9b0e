#pragma once
// The object brdf-render draws when it is not the analytic sphere: the
// built-in plane or an OBJ file, moved into the unit sphere's frame and
// optionally tilted (docs/brdf-render.md, "Meshes").
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace ibl::mesh {

// The built-in plane: a square facing +Z (the default camera), UVs with u along
// +X and v along +Y (tangent +X), two triangles; before normalising it spans [-1, 1]^2.
TriangleMesh builtInPlane();

// Centre = the centre of the bounding box; scale = 1 / the largest distance of a
// vertex from it, so the mesh fits the unit sphere and touches it.
void normaliseToUnitSphere(TriangleMesh& mesh);

// Rotates positions, normals and tangents by Rx(degrees) about world +X (the
// axis and sign of --theta): the plane's normal then makes that angle with +Z.
void tiltAboutX(TriangleMesh& mesh, double degrees);

// "plane" or an OBJ file, normalised and tilted.
TriangleMesh loadSceneMesh(const std::string& meshOption, double tiltDegrees);

}  // namespace ibl::mesh
