#include "render/radiance_cube.hpp"

#include "core/error.hpp"
#include "gl/texture_upload.hpp"

namespace ibl::render {

gl::Texture uploadRadianceCube(const CubeMap& cube, const EnvDistribution* dist) {
  const bool withPdf = dist && !dist->info.uniformFallback();
  if (cube.channels == 3 && !withPdf) return gl::createFloatCubeTexture(cube);
  if (withPdf &&
      (dist->info.faceSize != cube.faceSize || dist->table.size() != std::size_t(6) * cube.faceSize * cube.faceSize))
    throw ToolError("", "the environment distribution's face size " + std::to_string(dist->info.faceSize) +
                            " is not the map's " + std::to_string(cube.faceSize));
  const int channels = withPdf ? 4 : 3;
  CubeMap out(cube.faceSize, channels);
  const std::size_t perFace = static_cast<std::size_t>(cube.faceSize) * cube.faceSize;
  for (int f = 0; f < cube::kFaces; ++f)
    for (std::size_t k = 0; k < perFace; ++k) {
      for (int c = 0; c < 3; ++c)
        out.faces[f][k * channels + c] = cube.faces[f][k * cube.channels + (cube.channels >= 3 ? c : 0)];
      if (withPdf) out.faces[f][k * channels + 3] = dist->table[f * perFace + k].probability;
    }
  return gl::createFloatCubeTexture(out);
}

}  // namespace ibl::render
