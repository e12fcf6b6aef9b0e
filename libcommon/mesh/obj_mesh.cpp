#include "mesh/obj_mesh.hpp"

#include <algorithm>

#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <tiny_obj_loader.h>

#include "core/error.hpp"
#include "core/file_bytes.hpp"
#include "mesh/obj_syntax.hpp"

namespace ibl::mesh {

namespace {

bool finite(const std::vector<tinyobj::real_t>& values) {
  for (const auto v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

struct Corner {
  int position, normal, texcoord;
};

// v / |v| computed in double after dividing by the largest component, so that
// components near float's limits (1e-30 or 1e30) neither underflow nor overflow
// in the squares; the zero vector when v is zero or not finite.
glm::vec3 unitOrZero(const glm::vec3& v) {
  const double m = std::max({std::abs(double(v.x)), std::abs(double(v.y)), std::abs(double(v.z))});
  if (!(m > 0) || !std::isfinite(m)) return glm::vec3(0.0f);
  const glm::dvec3 d = glm::dvec3(v) / m;
  return glm::vec3(d / glm::length(d));
}

// Area-weighted: the tangent dP/du of each triangle, scaled by its area, summed per (position, uv) pair.
std::vector<glm::vec4> uvTangents(const std::vector<Corner>& corners, const std::vector<glm::vec3>& p,
                                  const tinyobj::attrib_t& a) {
  std::map<std::pair<int, int>, glm::vec3> sums;
  const auto uv = [&](int t) { return glm::vec2(a.texcoords[2 * t], a.texcoords[2 * t + 1]); };
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    const glm::vec3 e1 = p[k + 1] - p[k], e2 = p[k + 2] - p[k];
    const glm::vec2 d1 = uv(corners[k + 1].texcoord) - uv(corners[k].texcoord);
    const glm::vec2 d2 = uv(corners[k + 2].texcoord) - uv(corners[k].texcoord);
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 0)) continue;
    const glm::vec3 t = (e1 * d2.y - e2 * d1.y) / det;
    const float len = glm::length(t);
    if (!(len > 0) || !std::isfinite(len)) continue;
    const glm::vec3 weighted = t / len * (0.5f * glm::length(glm::cross(e1, e2)));
    for (int c = 0; c < 3; ++c) sums[{corners[k + c].position, corners[k + c].texcoord}] += weighted;
  }
  std::vector<glm::vec4> out;
  for (const auto& c : corners) {
    const auto it = sums.find({c.position, c.texcoord});
    const glm::vec3 t = it == sums.end() ? glm::vec3(0) : it->second;
    const float len = glm::length(t);
    out.push_back(len > 0 && std::isfinite(len) ? glm::vec4(t / len, 1) : glm::vec4(0));
  }
  return out;
}

}  // namespace

TriangleMesh parseObj(const std::string& name, std::string_view bytes) {
  const std::string syntax = objSyntaxProblem(bytes);
  if (!syntax.empty()) throw ToolError(name, syntax);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(std::string(bytes), "", config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw ToolError(name, "not a readable OBJ: " + why.substr(0, why.find('\n')));
  }
  const tinyobj::attrib_t& a = reader.GetAttrib();
  if (!finite(a.vertices) || !finite(a.normals) || !finite(a.texcoords))
    throw ToolError(name, "a vertex, normal or texture coordinate is NaN or infinite");
  const int nv = static_cast<int>(a.vertices.size() / 3), nn = static_cast<int>(a.normals.size() / 3),
            nt = static_cast<int>(a.texcoords.size() / 2);
  std::vector<Corner> corners;
  for (const auto& shape : reader.GetShapes()) {
    std::size_t at = 0;
    for (const unsigned char n : shape.mesh.num_face_vertices) {
      if (n != 3) throw ToolError(name, "a face of " + std::to_string(n) + " vertices after triangulation");
      for (int c = 0; c < 3; ++c) {
        const tinyobj::index_t& i = shape.mesh.indices.at(at + c);
        if (i.vertex_index < 0 || i.vertex_index >= nv || i.normal_index >= nn || i.texcoord_index >= nt ||
            i.normal_index < -1 || i.texcoord_index < -1)
          throw ToolError(name, "a face refers to a vertex, normal or texture coordinate that does not exist (" +
                                    std::to_string(nv) + " vertices, " + std::to_string(nn) + " normals, " +
                                    std::to_string(nt) + " texture coordinates)");
        corners.push_back({i.vertex_index, i.normal_index, i.texcoord_index});
      }
      at += 3;
    }
  }
  if (corners.empty()) throw ToolError(name, "no faces");

  TriangleMesh m;
  const auto vertex = [&](int i) { return glm::vec3(a.vertices[3 * i], a.vertices[3 * i + 1], a.vertices[3 * i + 2]); };
  bool allNormals = true, allUvs = true;
  for (const auto& c : corners) {
    m.positions.push_back(vertex(c.position));
    allNormals = allNormals && c.normal >= 0;
    allUvs = allUvs && c.texcoord >= 0;
  }
  // Drop degenerate triangles: they cover no pixel and have no normal.
  std::vector<Corner> kept;
  std::vector<glm::vec3> keptPositions;
  std::vector<glm::vec3> faceCross;
  for (std::size_t k = 0; k < corners.size(); k += 3) {
    const glm::vec3 cr = glm::cross(m.positions[k + 1] - m.positions[k], m.positions[k + 2] - m.positions[k]);
    if (unitOrZero(cr) == glm::vec3(0.0f)) continue;
    for (int c = 0; c < 3; ++c) {
      kept.push_back(corners[k + c]);
      keptPositions.push_back(m.positions[k + c]);
    }
    faceCross.push_back(cr);
  }
  if (kept.empty()) throw ToolError(name, "every triangle is degenerate (zero area)");
  corners = std::move(kept);
  m.positions = std::move(keptPositions);

  if (allNormals) {
    for (const auto& c : corners) {
      const glm::vec3 n(a.normals[3 * c.normal], a.normals[3 * c.normal + 1], a.normals[3 * c.normal + 2]);
      const glm::vec3 u = unitOrZero(n);
      if (u == glm::vec3(0.0f)) throw ToolError(name, "normal " + std::to_string(c.normal + 1) + " has zero length");
      m.normals.push_back(u);
    }
  } else {
    m.normalsComputed = true;
    // Summed per position value, not index: exporters split vertices at UV seams and poles.
    std::map<std::array<float, 3>, glm::vec3> sum;
    const auto key = [&](std::size_t k) {
      const glm::vec3 p = m.positions[k];
      return std::array<float, 3>{p.x, p.y, p.z};
    };
    for (std::size_t k = 0; k < corners.size(); ++k) sum[key(k)] += faceCross[k / 3];
    for (std::size_t k = 0; k < corners.size(); ++k) {
      // Faces of opposite orientation around a point can cancel (or the sum overflow):
      // the face's own normal then.
      const glm::vec3 n = sum[key(k)], face = faceCross[k / 3];
      const bool cancelled = !std::isfinite(glm::length(glm::dvec3(n))) ||
                             !(glm::length(glm::dvec3(n)) > 1e-6 * glm::length(glm::dvec3(face)));
      m.normals.push_back(unitOrZero(cancelled ? face : n));
    }
  }
  if (allUvs) {
    m.tangents = uvTangents(corners, m.positions, a);
    m.tangentsFromUvs = true;
  } else {
    m.tangents.assign(corners.size(), glm::vec4(0));
  }
  return m;
}

TriangleMesh loadObjFile(const std::filesystem::path& path) {
  const FileBytes bytes(path.string(), "OBJ file");
  return parseObj(path.string(), bytes.view());
}

}  // namespace ibl::mesh
