#pragma once
// OBJ to a TriangleMesh through tinyobjloader (polygons triangulated), checked:
// a syntax error, an index out of range, a non-finite number, no faces, or only
// degenerate triangles is a ToolError naming the source. Normals are the
// file's when every face vertex has one, else area-weighted vertex normals
// (the sum of the cross products of the faces around each position, vertices
// at the same coordinates counted as one position);
// tangents come from the UVs when every face vertex has one.
// The front end takes bytes (a fuzzer's input) or a file.
#include <filesystem>
#include <string>
#include <string_view>

#include "mesh/triangle_mesh.hpp"

namespace ibl::mesh {

// name: what error messages call the source (a file name).
TriangleMesh parseObj(const std::string& name, std::string_view bytes);
TriangleMesh loadObjFile(const std::filesystem::path& path);

}  // namespace ibl::mesh
