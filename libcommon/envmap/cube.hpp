#pragma once
// Cube-map conventions (docs/conventions.md): faces in OpenGL order +X -X +Y -Y +Z -Z,
// texel (i, j) with j = 0 the face image's top row, face coordinates
// a = 2 (i + .5)/F - 1, b = 2 (j + .5)/F - 1, directions from the OpenGL
// cube-map selection table.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/large_page_allocator.hpp"
#include "envmap/reconstruction.hpp"

namespace ibl {

namespace cube {

constexpr int kFaces = 6;
// Short names used in file names and metadata: px nx py ny pz nz.
const std::array<std::string, kFaces>& faceSuffixes();
// Names used in metadata and messages: +X -X +Y -Y +Z -Z.
const std::array<std::string, kFaces>& faceNames();

// Direction (not normalised) for face coordinates (a, b) in [-1, 1] (or beyond, on the face's plane).
glm::dvec3 faceDirection(int face, double a, double b);
// Normalised centre direction of texel (i, j) on a face of size F.
glm::dvec3 texelCenterDirection(int face, int i, int j, int faceSize);

struct FaceCoord {
  int face;
  double a, b;  // in [-1, 1]
};
// The face a direction selects (OpenGL's major-axis rule) and its coordinates on it.
FaceCoord faceCoordOf(const glm::dvec3& d);

struct Texel {
  int face, i, j;
  bool operator==(const Texel&) const = default;
};
Texel texelOf(const glm::dvec3& d, int faceSize);

// Exact solid angle of texel (i, j) of a face of size F (area-element corner formula).
double texelSolidAngle(int i, int j, int faceSize);

// The same solid angles for every texel of face size F from one table of the corner formula's
// (F + 1)^2 terms, shared by the six faces (a 256-face cube has 393216 texels): at(i, j) equals
// texelSolidAngle(i, j, F) to the bit.
class FaceSolidAngles {
 public:
  explicit FaceSolidAngles(int faceSize);
  double at(int i, int j) const {
    const std::size_t c = static_cast<std::size_t>(j) * corners_ + i;
    return terms_[c] - terms_[c + corners_] - terms_[c + 1] + terms_[c + corners_ + 1];
  }

 private:
  std::size_t corners_;  // per side: F + 1
  std::vector<double> terms_;
};

}  // namespace cube

// Six square faces of size F, each stored as a row-major image (row 0 at the top), RGB float.
struct CubeMap {
  int faceSize = 0;
  int channels = 3;
  std::array<PixelBuffer, cube::kFaces> faces;  // large ones on huge pages
  // What the texels average of the lat-long map they came from (brdfibl:reconstruction).
  Reconstruction reconstruction = Reconstruction::Bilinear;

  CubeMap() = default;
  CubeMap(int size, int channelCount);
  float* texel(int face, int i, int j) { return &faces[face][(static_cast<std::size_t>(j) * faceSize + i) * channels]; }
  const float* texel(int face, int i, int j) const {
    return &faces[face][(static_cast<std::size_t>(j) * faceSize + i) * channels];
  }
};

}  // namespace ibl
