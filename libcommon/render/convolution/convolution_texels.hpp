#pragma once
// The texels the convolution mode visits, on the CPU: the cube's coarser
// power-preserving levels, the cone of the object's visible normals, and the
// list of texels left after skipping zero radiance and texels entirely below
// every visible normal's horizon, in linear or decreasing-power order, packed
// as the table shaders/render/convolution.frag reads.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "envmap/cube.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/convolution/power_centroids.hpp"
#include "render/convolution/texel_cut.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// Level l+1 of a cube: face size F/2, each texel the solid-angle-weighted mean
// of its 4 children, so every texel keeps its power (sum of L x solid angle).
// ToolError when F is odd.
CubeMap coarserLevel(const CubeMap& finer);

// The cube at level `level` (0 = itself); ToolError when F is not divisible by 2^level.
CubeMap cubeLevel(const CubeMap& cube, int level);
// The coarsest level whose faces still have at least one texel (F divided by 2 while even).
int coarsestLevel(int faceSize);

// A cone of directions: every visible shading normal N has angle(N, axis) <= halfAngle.
struct NormalCone {
  glm::dvec3 axis{0, 0, 1};
  double halfAngle = 0;  // radians, in [0, pi]
};

// The unit sphere's visible normals under the settings' camera: ortho, the
// normals at the object pixels' centres (their largest tilt from +Z); persp,
// the cap the camera sees (N.z > 1/d). A mesh supplies its own cone.
NormalCone sphereNormalCone(const RenderSettings& settings);
// A mesh's (already tilted) visible shading normals: ortho, each triangle's vertex
// normals oriented to the side the camera sees (two-sided faces flip a back face's),
// and +Z when one of them is within 1e-3 of the horizon (frame.glsl bends such a
// normal toward V); the hemisphere N.z >= 0 when that cone is wider. Persp: every
// direction (V varies per pixel, so nothing is skipped).
NormalCone meshNormalCone(const mesh::TriangleMesh& mesh, const RenderSettings& settings);

// A texel as the shader reads it: three RGBA32F entries.
struct ConvolutionTexel {
  float world[3];    // the texel's direction in the world (R applied), unit: its centre or power centroid
  float solidAngle;  // exact (corner formula)
  float radiance[3];
  float sinHalfAngle;  // sine of the texel's bounding-cone half-angle (its direction to its farthest corner)
  float face;          // 0..5
  float a0, b0;        // the texel's lower face-coordinate corner
  float size;          // 2 / F: its width in face coordinates
};

struct TexelList {
  int faceSize = 0;
  std::vector<ConvolutionTexel> texels;  // in visiting order
  std::uint64_t skippedZero = 0;         // texels of zero radiance
  std::uint64_t skippedHorizon = 0;      // texels below every visible normal's horizon
};

// Skips texels with zero radiance (in every channel) and texels whose bounding
// cone is entirely below the horizon of every normal of `cone`:
// angle(direction, axis) >= pi/2 + cone.halfAngle + texel half-angle. A texel's
// direction is its centre's, or with `centroids` (of this level) its power centroid's
// where it has one; its bounding cone is about that direction.
TexelList convolutionTexels(const CubeMap& cube, const glm::dmat3& envToWorld, const NormalCone& cone,
                            ConvolutionOrder order, const PowerCentroids* centroids = nullptr);

// The same for a cut (render/convolution/texel_cut) of levels[0..] with their power centroids: each texel
// of the cut at its level's radiance, solid angle and corners, at its power centroid (level 0:
// its centre). faceSize: the finest face size the cut holds.
TexelList convolutionTexels(const std::vector<CubeMap>& levels, const std::vector<PowerCentroids>& centroids,
                            const std::vector<CutTexel>& cut, const glm::dmat3& envToWorld, const NormalCone& cone,
                            ConvolutionOrder order);

// Power of a texel for the luminance order: Y(L) x solid angle (CONVENTIONS' luminance).
double texelPower(const ConvolutionTexel& t);

}  // namespace ibl::render
