#include "envmap/environment_cube_input.hpp"

#include <string>

#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/environment_input.hpp"
#include "envmap/latlong_to_cube.hpp"
#include "image/image_io.hpp"
#include "image/pixel_check.hpp"

namespace ibl {

namespace {

std::size_t enforceValidCube(CubeMap& cube, const std::string& file, bool sanitize) {
  // One face at a time as an image, so the rule and the message are pixel_check's.
  std::size_t total = 0;
  for (int face = 0; face < cube::kFaces; ++face) {
    Image img(cube.faceSize, cube.faceSize, cube.channels);
    img.pixels = std::move(cube.faces[face]);
    try {
      total += enforceValidRadiance(img, file, sanitize);
    } catch (const ToolError& e) {
      throw ToolError(file, "face " + cube::faceNames()[face] + ": " + e.what(), e.exitCode());
    }
    cube.faces[face] = std::move(img.pixels);
  }
  return total;
}

}  // namespace

CheckedCube readCheckedCube(const std::filesystem::path& path, bool sanitize) {
  CheckedCube result{readCube(path), 0};
  result.sanitizedValues = enforceValidCube(result.cube, path.string(), sanitize);
  return result;
}

EnvironmentCube readEnvironmentCube(const std::filesystem::path& path, int faceSize, bool sanitize, int threads,
                                    std::optional<Reconstruction> reconstruction) {
  const std::string name = path.string();
  EnvironmentCube result;
  const bool facesLayout = name.find('%') != std::string::npos;
  if (!facesLayout) {
    Image image = readImage(path);
    if (!isCubeImage(image)) {
      result.fromLatlong = true;
      LatlongInput in = checkLatlong(std::move(image), name, sanitize);
      result.sanitizedValues = in.sanitizedValues;
      result.cube = latlongToCube(in.rgb, faceSize > 0 ? faceSize : defaultFaceSize(in.rgb.width), threads,
                                  reconstruction.value_or(Reconstruction::Bilinear));
      return result;
    }
    result.cube = unpackCube(image, path);
  } else {
    result.cube = readCube(path);
  }
  if (faceSize > 0 && faceSize != result.cube.faceSize)
    throw ToolError(name,
                    "is a cube of face size " + std::to_string(result.cube.faceSize) + "; --face-size " +
                        std::to_string(faceSize) + " only applies to lat-long maps",
                    kExitUsage);
  if (reconstruction && *reconstruction != result.cube.reconstruction)
    throw ToolError(name,
                    "is a cube of " + reconstructionName(result.cube.reconstruction) +
                        " reconstruction; --reconstruction " + reconstructionName(*reconstruction) +
                        " only applies to lat-long maps",
                    kExitUsage);
  result.sanitizedValues = enforceValidCube(result.cube, name, sanitize);
  return result;
}

}  // namespace ibl
