#include "render/convolution/convolution_texels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "render/render_program.hpp"

namespace ibl::render {

namespace {

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
}

float channel(const CubeMap& cube, int face, int i, int j, int c) {
  return cube.texel(face, i, j)[cube.channels >= 3 ? c : 0];
}

// Face coordinate of corner i of a face of size F: 2 i / F - 1.
double faceCoordinate(int i, int faceSize) {
  return 2.0 * i / faceSize - 1.0;
}

// The unit direction of texel corner (i, j) of a face of size F (i, j in 0..F).
glm::dvec3 cornerDirection(int face, int i, int j, int faceSize) {
  return glm::normalize(cube::faceDirection(face, faceCoordinate(i, faceSize), faceCoordinate(j, faceSize)));
}

}  // namespace

CubeMap coarserLevel(const CubeMap& finer) {
  if (finer.faceSize % 2 != 0 || finer.faceSize < 2)
    throw ToolError("", "a cube of face size " + std::to_string(finer.faceSize) + " has no coarser level");
  const int f = finer.faceSize / 2;
  CubeMap out(f, finer.channels);
  const cube::FaceSolidAngles solidAngles(finer.faceSize);  // texelSolidAngle's values, from one table
  std::vector<double> sum(finer.channels);
  for (int face = 0; face < cube::kFaces; ++face)
    for (int j = 0; j < f; ++j)
      for (int i = 0; i < f; ++i) {
        double total = 0;
        std::fill(sum.begin(), sum.end(), 0.0);
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const double w = solidAngles.at(2 * i + di, 2 * j + dj);
            total += w;
            const float* t = finer.texel(face, 2 * i + di, 2 * j + dj);
            for (int c = 0; c < finer.channels; ++c) sum[c] += w * t[c];
          }
        float* o = out.texel(face, i, j);
        for (int c = 0; c < finer.channels; ++c) o[c] = static_cast<float>(sum[c] / total);
      }
  return out;
}

int coarsestLevel(int faceSize) {
  int level = 0;
  while (faceSize % 2 == 0 && faceSize > 1) {
    faceSize /= 2;
    ++level;
  }
  return level;
}

CubeMap cubeLevel(const CubeMap& cube, int level) {
  if (level > coarsestLevel(cube.faceSize))
    throw ToolError("",
                    "--level " + std::to_string(level) + ": a cube of face size " + std::to_string(cube.faceSize) +
                        " has levels 0 to " + std::to_string(coarsestLevel(cube.faceSize)),
                    kExitUsage);
  CubeMap out = cube;
  for (int l = 0; l < level; ++l) out = coarserLevel(out);
  return out;
}

NormalCone sphereNormalCone(const RenderSettings& s) {
  NormalCone cone;
  if (s.camera == Camera::Persp) {
    // Points the camera at (0, 0, d) sees have N.z > 1/d.
    cone.halfAngle = std::acos(1.0 / cameraDistance(s));
    return cone;
  }
  // The same pixel centres and test as frame.glsl: r^2 < 1 on the image plane.
  const double aspect = static_cast<double>(s.width) / s.height;
  double minZ = 1;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const double px = ((x + 0.5) / s.width * 2 - 1) * kHalfHeight * aspect;
      const double py = ((y + 0.5) / s.height * 2 - 1) * kHalfHeight;
      const double r2 = px * px + py * py;
      if (r2 < 1) minZ = std::min(minZ, std::sqrt(1 - r2));
    }
  // A little margin for float rounding in the shader's normal.
  cone.halfAngle = std::min(M_PI / 2, std::acos(minZ) + 1e-4);
  return cone;
}

NormalCone meshNormalCone(const mesh::TriangleMesh& mesh, const RenderSettings& s) {
  NormalCone hemisphere;
  hemisphere.halfAngle = M_PI / 2;
  if (s.camera == Camera::Persp) {
    NormalCone all;
    all.halfAngle = M_PI;
    return all;
  }
  std::vector<glm::dvec3> normals;
  normals.reserve(mesh.normals.size() + 1);
  bool nearHorizon = false;
  for (std::size_t t = 0; t + 2 < mesh.positions.size(); t += 3) {
    const glm::dvec3 p0(mesh.positions[t]), p1(mesh.positions[t + 1]), p2(mesh.positions[t + 2]);
    const double facing = glm::cross(p1 - p0, p2 - p0).z >= 0 ? 1.0 : -1.0;  // counter-clockwise seen from +Z
    for (std::size_t v = t; v < t + 3; ++v) {
      const glm::dvec3 n = facing * glm::normalize(glm::dvec3(mesh.normals[v]));
      nearHorizon = nearHorizon || n.z < 1e-3;
      normals.push_back(n);
    }
  }
  if (nearHorizon) normals.push_back({0, 0, 1});
  glm::dvec3 sum(0.0);
  for (const auto& n : normals) sum += n;
  if (normals.empty() || glm::length(sum) < 1e-9) return hemisphere;
  NormalCone cone;
  cone.axis = glm::normalize(sum);
  double half = 0;
  for (const auto& n : normals) half = std::max(half, std::acos(std::clamp(glm::dot(n, cone.axis), -1.0, 1.0)));
  // The cone holds the normalised blends of its members only while it is convex (<= 90 degrees).
  cone.halfAngle = half + 1e-4;
  return cone.halfAngle < M_PI / 2 ? cone : hemisphere;
}

double texelPower(const ConvolutionTexel& t) {
  return (0.2126 * t.radiance[0] + 0.7152 * t.radiance[1] + 0.0722 * t.radiance[2]) * t.solidAngle;
}

namespace {

// Texel (face, i, j) of `cube` (corners: its four corner directions, unit) appended to the list
// as the shader reads it, or counted as skipped (convolutionTexels).
void appendTexel(const CubeMap& cube, int face, int i, int j, double solidAngle,
                 const std::array<glm::dvec3, 4>& corners, const PowerCentroids* centroids,
                 const glm::dmat3& envToWorld, const NormalCone& cone, TexelList& list) {
  const int f = cube.faceSize;
  ConvolutionTexel t{};
  bool zero = true;
  for (int c = 0; c < 3; ++c) {
    t.radiance[c] = channel(cube, face, i, j, c);
    zero = zero && t.radiance[c] == 0.0f;
  }
  if (zero) {
    ++list.skippedZero;
    return;
  }
  glm::dvec3 direction = cube::texelCenterDirection(face, i, j, f);
  if (centroids && glm::dot(centroids->at(face, i, j), centroids->at(face, i, j)) > 0)
    direction = glm::normalize(centroids->at(face, i, j));
  // The farthest corner: acos decreases, so the smallest cosine.
  double nearest = 1;
  for (const glm::dvec3& corner : corners) nearest = std::min(nearest, glm::dot(direction, corner));
  const double half = std::acos(std::clamp(nearest, -1.0, 1.0)) + 1e-6;  // + float rounding of the shader's directions
  const glm::dvec3 world = glm::normalize(envToWorld * direction);
  if (angleBetween(world, glm::normalize(cone.axis)) >= M_PI / 2 + cone.halfAngle + half) {
    ++list.skippedHorizon;
    return;
  }
  for (int c = 0; c < 3; ++c) t.world[c] = static_cast<float>(world[c]);
  t.solidAngle = static_cast<float>(solidAngle);
  t.sinHalfAngle = static_cast<float>(std::sin(std::min(half, M_PI / 2)));
  t.face = static_cast<float>(face);
  t.a0 = static_cast<float>(faceCoordinate(i, f));
  t.b0 = static_cast<float>(faceCoordinate(j, f));
  t.size = static_cast<float>(2.0 / f);
  list.texels.push_back(t);
}

void sortByDecreasingPower(TexelList& list) {
  // Ties keep storage order, so the order is deterministic: one sort of (-power, index) keys,
  // the stable sort's order without its indirect comparisons.
  std::vector<std::pair<double, std::uint32_t>> keys(list.texels.size());
  for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = {-texelPower(list.texels[k]), static_cast<std::uint32_t>(k)};
  std::sort(keys.begin(), keys.end());
  std::vector<ConvolutionTexel> sorted;
  sorted.reserve(keys.size());
  for (const auto& key : keys) sorted.push_back(list.texels[key.second]);
  list.texels = std::move(sorted);
}

}  // namespace

TexelList convolutionTexels(const CubeMap& cube, const glm::dmat3& envToWorld, const NormalCone& cone,
                            ConvolutionOrder order, const PowerCentroids* centroids) {
  if (centroids && centroids->faceSize != cube.faceSize)
    throw ToolError("", "power centroids of face size " + std::to_string(centroids->faceSize) + " for a cube of " +
                            std::to_string(cube.faceSize));
  TexelList list;
  const int f = list.faceSize = cube.faceSize;
  // Per-corner tables (a 256-face cube has 393216 texels): the solid angles' corner terms, shared
  // by every face, and each face's unit corner directions (the same expression as texelCorners,
  // so the same values).
  const int g = f + 1;
  const cube::FaceSolidAngles solidAngles(f);
  std::vector<glm::dvec3> corners(static_cast<std::size_t>(g) * g);
  list.texels.reserve(static_cast<std::size_t>(cube::kFaces) * f * f);
  for (int face = 0; face < cube::kFaces; ++face) {
    for (int j = 0; j < g; ++j)
      for (int i = 0; i < g; ++i) corners[static_cast<std::size_t>(j) * g + i] = cornerDirection(face, i, j, f);
    for (int j = 0; j < f; ++j)
      for (int i = 0; i < f; ++i) {
        const std::size_t c00 = static_cast<std::size_t>(j) * g + i;
        appendTexel(cube, face, i, j, solidAngles.at(i, j),
                    {corners[c00], corners[c00 + 1], corners[c00 + g], corners[c00 + g + 1]}, centroids, envToWorld,
                    cone, list);
      }
  }
  if (order == ConvolutionOrder::Luminance) sortByDecreasingPower(list);
  return list;
}

TexelList convolutionTexels(const std::vector<CubeMap>& levels, const std::vector<PowerCentroids>& centroids,
                            const std::vector<CutTexel>& cut, const glm::dmat3& envToWorld, const NormalCone& cone,
                            ConvolutionOrder order) {
  TexelList list;
  list.faceSize = 0;
  list.texels.reserve(cut.size());
  for (const CutTexel& c : cut) {
    const CubeMap& cube = levels.at(c.level);
    const int f = cube.faceSize;
    list.faceSize = std::max(list.faceSize, f);
    appendTexel(cube, c.face, c.i, c.j, cube::texelSolidAngle(c.i, c.j, f),
                {cornerDirection(c.face, c.i, c.j, f), cornerDirection(c.face, c.i + 1, c.j, f),
                 cornerDirection(c.face, c.i, c.j + 1, f), cornerDirection(c.face, c.i + 1, c.j + 1, f)},
                c.level > 0 ? &centroids.at(c.level) : nullptr, envToWorld, cone, list);
  }
  if (order == ConvolutionOrder::Luminance) sortByDecreasingPower(list);
  return list;
}

}  // namespace ibl::render
