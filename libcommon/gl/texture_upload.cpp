#include "gl/texture_upload.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "gl/errors.hpp"

namespace ibl::gl {

namespace {

struct Format {
  GLint internal;
  GLenum external;
};

Format floatFormat(int channels) {
  switch (channels) {
    case 1:
      return {GL_R32F, GL_RED};
    case 2:
      return {GL_RG32F, GL_RG};
    case 3:
      return {GL_RGB32F, GL_RGB};
    case 4:
      return {GL_RGBA32F, GL_RGBA};
  }
  throw ToolError("", "cannot make a float texture with " + std::to_string(channels) + " channels");
}

void setNearestClamped(GLenum target) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
}

// Tightly packed float rows: alignment 4 always holds, but a caller may have
// changed the row length or skips, so set every unpack parameter we rely on.
void resetUnpack() {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
}

}  // namespace

Texture createFloatTexture2D(int width, int height, int channels, const float* topRowFirst) {
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  std::vector<float> flipped(row * height);
  for (int y = 0; y < height; ++y)
    std::copy_n(topRowFirst + row * y, row, flipped.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)));
  return createFloatTexture2DBottomRowFirst(width, height, channels, flipped.data());
}

Texture createFloatTexture2DBottomRowFirst(int width, int height, int channels, const float* bottomRowFirst) {
  const Format f = floatFormat(channels);
  Texture tex = Texture::create();
  glBindTexture(GL_TEXTURE_2D, tex.id());
  resetUnpack();
  glTexImage2D(GL_TEXTURE_2D, 0, f.internal, width, height, 0, f.external, GL_FLOAT, bottomRowFirst);
  setNearestClamped(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
  checkGlError("uploading a " + std::to_string(width) + "x" + std::to_string(height) + " float texture");
  return tex;
}

Texture createFloatTexture2D(const Image& image) {
  return createFloatTexture2D(image.width, image.height, image.channels, image.pixels.data());
}

Texture createFloatCubeTexture(const CubeMap& cube) {
  const Format f = floatFormat(cube.channels);
  Texture tex = Texture::create();
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
  resetUnpack();
  for (int face = 0; face < cube::kFaces; ++face)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, f.internal, cube.faceSize, cube.faceSize, 0, f.external,
                 GL_FLOAT, cube.faces[face].data());
  setNearestClamped(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  checkGlError("uploading a cube map of face size " + std::to_string(cube.faceSize));
  return tex;
}

}  // namespace ibl::gl
