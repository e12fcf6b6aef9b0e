#include "envmap/cube_layout.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "image/image_io.hpp"

namespace ibl {

namespace fs = std::filesystem;

std::string layoutName(CubeLayout layout) {
  switch (layout) {
    case CubeLayout::Strip:
      return "strip";
    case CubeLayout::HCross:
      return "hcross";
    case CubeLayout::VCross:
      return "vcross";
    default:
      return "faces";
  }
}

std::optional<CubeLayout> parseLayout(const std::string& name) {
  for (CubeLayout l : {CubeLayout::Strip, CubeLayout::HCross, CubeLayout::VCross, CubeLayout::Faces})
    if (layoutName(l) == name) return l;
  return std::nullopt;
}

glm::ivec2 layoutCells(CubeLayout layout) {
  switch (layout) {
    case CubeLayout::Strip:
      return {6, 1};
    case CubeLayout::HCross:
      return {4, 3};
    case CubeLayout::VCross:
      return {3, 4};
    default:
      return {1, 1};
  }
}

FacePlacement facePlacement(CubeLayout layout, int face) {
  if (layout == CubeLayout::Strip) return {face, 0, false};
  if (layout == CubeLayout::Faces) return {0, 0, false};
  // Both crosses: -X +Z +X around the centre row, +Y above +Z, -Y below it.
  // The horizontal cross ends the row with -Z; the vertical one puts -Z under
  // -Y, turned by 180 degrees so every shared edge is continuous.
  static constexpr std::array<FacePlacement, 6> hcross{
      {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {3, 1, false}}};
  FacePlacement p = hcross[face];
  if (layout == CubeLayout::VCross && face == 5) p = {1, 3, true};
  return p;
}

namespace {

void copyFace(const CubeMap& cube, int face, Image& image, FacePlacement p) {
  const int F = cube.faceSize, C = cube.channels;
  for (int j = 0; j < F; ++j)
    for (int i = 0; i < F; ++i) {
      const int si = p.rotated180 ? F - 1 - i : i, sj = p.rotated180 ? F - 1 - j : j;
      const float* src = cube.texel(face, si, sj);
      float* dst = &image.pixels[image.index(p.column * F + i, p.row * F + j)];
      std::copy(src, src + C, dst);
    }
}

void readFace(const Image& image, FacePlacement p, CubeMap& cube, int face) {
  const int F = cube.faceSize, C = cube.channels;
  for (int j = 0; j < F; ++j)
    for (int i = 0; i < F; ++i) {
      const int si = p.rotated180 ? F - 1 - i : i, sj = p.rotated180 ? F - 1 - j : j;
      const float* src = &image.pixels[image.index(p.column * F + i, p.row * F + j)];
      std::copy(src, src + C, cube.texel(face, si, sj));
    }
}

void stampMetadata(Image& image, const CubeMap& cube, CubeLayout layout) {
  image.metadata[cubemeta::kLayout] = layoutName(layout);
  image.metadata[cubemeta::kFaceOrder] = cubemeta::kFaceOrderValue;
  image.metadata[kReconstructionKey] = reconstructionName(cube.reconstruction);
}

// A file without the attribute predates the choice: its texels are bilinear.
Reconstruction reconstructionOf(const Image& image, const fs::path& path) {
  auto it = image.metadata.find(kReconstructionKey);
  if (it == image.metadata.end()) return Reconstruction::Bilinear;
  if (auto r = parseReconstruction(it->second)) return *r;
  throw ToolError(path.string(), kReconstructionKey + " metadata says '" + it->second + "', expected bilinear or box");
}

void checkMetadata(const Image& image, const fs::path& path, CubeLayout expected) {
  auto it = image.metadata.find(cubemeta::kLayout);
  if (it == image.metadata.end())
    throw ToolError(path.string(),
                    "not a cube file: no " + cubemeta::kLayout + " metadata (convert lat-long maps with latlong2cube)");
  if (it->second != layoutName(expected))
    throw ToolError(path.string(),
                    "cube layout metadata says '" + it->second + "', expected '" + layoutName(expected) + "'");
  auto order = image.metadata.find(cubemeta::kFaceOrder);
  if (order == image.metadata.end() || order->second != cubemeta::kFaceOrderValue)
    throw ToolError(path.string(), "cube face order metadata missing or not '" + cubemeta::kFaceOrderValue + "'");
}

}  // namespace

Image packCube(const CubeMap& cube, CubeLayout layout) {
  const glm::ivec2 cells = layoutCells(layout);
  Image image(cells.x * cube.faceSize, cells.y * cube.faceSize, cube.channels);
  for (int f = 0; f < cube::kFaces; ++f) copyFace(cube, f, image, facePlacement(layout, f));
  stampMetadata(image, cube, layout);
  return image;
}

Image faceImage(const CubeMap& cube, int face) {
  Image image(cube.faceSize, cube.faceSize, cube.channels);
  copyFace(cube, face, image, {0, 0, false});
  stampMetadata(image, cube, CubeLayout::Faces);
  image.metadata[cubemeta::kFace] = cube::faceNames()[face];
  return image;
}

fs::path facePath(const fs::path& pattern, int face) {
  std::string s = pattern.string();
  auto pos = s.rfind('%');
  if (pos == std::string::npos) throw ToolError(s, "the faces layout needs a '%' in the file name");
  s.replace(pos, 1, cube::faceSuffixes()[face]);
  return s;
}

void writeCube(const fs::path& path, const CubeMap& cube, CubeLayout layout, const WriteOptions& options) {
  if (layout == CubeLayout::Faces) {
    // All six to their temporaries first, then renamed: a full disk leaves no partial set of faces.
    std::vector<Image> faces;
    std::vector<std::pair<fs::path, const Image*>> files;
    for (int f = 0; f < cube::kFaces; ++f) faces.push_back(faceImage(cube, f));
    for (int f = 0; f < cube::kFaces; ++f) files.emplace_back(facePath(path, f), &faces[f]);
    writeImagesTogether(files, options);
    return;
  }
  writeImage(path, packCube(cube, layout), options);
}

bool isCubeImage(const Image& image) {
  return image.metadata.count(cubemeta::kLayout) != 0;
}

CubeMap unpackCube(const Image& image, const fs::path& path) {
  auto it = image.metadata.find(cubemeta::kLayout);
  if (it == image.metadata.end()) checkMetadata(image, path, CubeLayout::Strip);  // throws
  const auto layout = parseLayout(it->second);
  if (!layout || *layout == CubeLayout::Faces)
    throw ToolError(path.string(), "cube layout metadata '" + it->second +
                                       "' is not strip, hcross or vcross (a single face needs a '%' pattern)");
  checkMetadata(image, path, *layout);
  const glm::ivec2 cells = layoutCells(*layout);
  if (image.width % cells.x != 0 || image.width / cells.x * cells.y != image.height || image.width == 0)
    throw ToolError(path.string(), "size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                       " does not fit the " + it->second + " layout");
  CubeMap cube(image.width / cells.x, image.channels);
  cube.reconstruction = reconstructionOf(image, path);
  for (int f = 0; f < cube::kFaces; ++f) readFace(image, facePlacement(*layout, f), cube, f);
  return cube;
}

void readFaceInto(CubeMap& cube, const Image& image, int face, const fs::path& file) {
  checkMetadata(image, file, CubeLayout::Faces);
  auto name = image.metadata.find(cubemeta::kFace);
  if (name == image.metadata.end() || name->second != cube::faceNames()[face])
    throw ToolError(file.string(), "face metadata does not say " + cube::faceNames()[face]);
  if (image.width != image.height) throw ToolError(file.string(), "cube face is not square");
  const Reconstruction reconstruction = reconstructionOf(image, file);
  if (face == 0) {
    cube = CubeMap(image.width, image.channels);
    cube.reconstruction = reconstruction;
  }
  if (image.width != cube.faceSize || image.channels != cube.channels)
    throw ToolError(file.string(), "face size or channels differ from the +X face");
  if (reconstruction != cube.reconstruction)
    throw ToolError(file.string(), kReconstructionKey + " metadata says " + reconstructionName(reconstruction) +
                                       ", the +X face's says " + reconstructionName(cube.reconstruction));
  readFace(image, {0, 0, false}, cube, face);
}

CubeMap readCube(const fs::path& path) {
  if (path.string().find('%') == std::string::npos) return unpackCube(readImage(path), path);
  CubeMap cube;
  for (int f = 0; f < cube::kFaces; ++f) {
    const fs::path facefile = facePath(path, f);
    readFaceInto(cube, readImage(facefile), f, facefile);
  }
  return cube;
}

}  // namespace ibl
