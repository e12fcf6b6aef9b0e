#pragma once
// How the six faces of a cube map are arranged in files, and the EXR metadata
// that names the arrangement. Readers check the metadata and refuse files without it.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "envmap/cube.hpp"
#include "image/image.hpp"
#include "image/image_io.hpp"

namespace ibl {

enum class CubeLayout { Strip, HCross, VCross, Faces };

std::string layoutName(CubeLayout layout);
std::optional<CubeLayout> parseLayout(const std::string& name);

// Metadata keys every cube file carries.
namespace cubemeta {
inline const std::string kLayout = "brdfibl:cubeLayout";    // strip | hcross | vcross | faces
inline const std::string kFaceOrder = "brdfibl:faceOrder";  // always kFaceOrderValue
inline const std::string kFace = "brdfibl:face";            // faces layout: which face this file holds
inline const std::string kFaceOrderValue = "+X -X +Y -Y +Z -Z";
}  // namespace cubemeta

// Where a face sits in a packed layout: cell (column, row) in units of F, and
// whether its image is rotated by 180 degrees (only -Z of the vertical cross).
struct FacePlacement {
  int column, row;
  bool rotated180;
};
// Image size of a packed layout, in faces.
glm::ivec2 layoutCells(CubeLayout layout);
FacePlacement facePlacement(CubeLayout layout, int face);

// Packs a cube into one image (strip, hcross, vcross) with its metadata.
Image packCube(const CubeMap& cube, CubeLayout layout);
// One face as its own image (faces layout), with its metadata.
Image faceImage(const CubeMap& cube, int face);

// File name of one face for the faces layout: '%' replaced by px nx py ny pz nz.
std::filesystem::path facePath(const std::filesystem::path& pattern, int face);

// Writes a cube in any layout; for Faces, path must contain '%'. All files atomic.
void writeCube(const std::filesystem::path& path, const CubeMap& cube, CubeLayout layout, const WriteOptions& options);

// True when an image carries cube-layout metadata.
bool isCubeImage(const Image& image);
// Reads a cube file of any layout (a path containing '%' means the faces layout),
// checking its metadata and size; throws ToolError naming the file otherwise.
CubeMap readCube(const std::filesystem::path& path);
// Unpacks an image already read (strip, hcross, vcross); path is for messages.
CubeMap unpackCube(const Image& image, const std::filesystem::path& path);
// Checks one image of the faces layout, read from `file`, and copies it into face `face`
// of `cube`; face 0 (+X) sets the cube's size and channels, the others must match it.
void readFaceInto(CubeMap& cube, const Image& image, int face, const std::filesystem::path& file);

}  // namespace ibl
