// The OBJ front end (mesh/obj_syntax's line check, then tinyobjloader and our
// normals and tangents), then the fit into the unit sphere brdf-render applies.
// Invariants of an accepted mesh: whole triangles, one unit normal and one
// tangent per vertex, every value finite, and the fitted mesh inside the unit sphere.
#include <cmath>
#include <string_view>

#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "mesh/obj_mesh.hpp"
#include "mesh/scene_mesh.hpp"

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void fuzzObjMesh(const std::uint8_t* data, std::size_t size) {
  try {
    ibl::mesh::TriangleMesh mesh =
        ibl::mesh::parseObj("fuzz.obj", std::string_view(reinterpret_cast<const char*>(data), size));
    FUZZ_CHECK(!mesh.positions.empty() && mesh.positions.size() % 3 == 0);
    FUZZ_CHECK(mesh.normals.size() == mesh.positions.size() && mesh.tangents.size() == mesh.positions.size());
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
      FUZZ_CHECK(finite(mesh.positions[k]) && finite(mesh.normals[k]));
      FUZZ_CHECK(std::abs(glm::length(mesh.normals[k]) - 1.0f) < 1e-3f);
    }
    ibl::mesh::normaliseToUnitSphere(mesh);
    for (const glm::vec3& p : mesh.positions) FUZZ_CHECK(finite(p) && glm::length(p) <= 1.0f + 1e-4f);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("obj_mesh", fuzzObjMesh)
