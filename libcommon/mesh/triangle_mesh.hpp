#pragma once
// A mesh as brdf-render draws it: unindexed triangles (three vertices each) with
// a unit normal and a tangent per vertex (docs/brdf-render.md, "Meshes").
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ibl::mesh {

struct TriangleMesh {
  std::vector<glm::vec3> positions;  // 3 per triangle, counter-clockwise seen from the front
  std::vector<glm::vec3> normals;    // unit
  // xyz: tangent X from the UVs (dP/du, not yet orthogonal to N); w = 1 when
  // valid, 0 when the renderer applies the sphere rule X = normalize(cross(+Y, N)).
  std::vector<glm::vec4> tangents;
  bool normalsComputed = false;  // the file had no normals: area-weighted vertex normals
  bool tangentsFromUvs = false;

  std::size_t triangles() const { return positions.size() / 3; }
};

}  // namespace ibl::mesh
