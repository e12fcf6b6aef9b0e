#pragma once
// Float textures from images in the project's layouts.
//
// 2D: the image's row 0 (its top) goes to GL row H-1, mirroring
// FloatRenderTarget's readback, so texelFetch(tex, ivec2(gl_FragCoord.xy))
// in a draw into a target of the same size reads the matching pixel.
//
// Cube: each face image is uploaded row 0 first, unflipped: that is what the
// OpenGL cube-map selection table in CONVENTIONS assumes (its t axis points
// down the face image), and gl_cube_convention_test proves it on the driver.
#include "envmap/cube.hpp"
#include "gl/objects.hpp"
#include "image/image.hpp"

namespace ibl::gl {

// 1 to 4 channels, stored as R32F, RG32F, RGB32F or RGBA32F, GL_NEAREST, one level.
Texture createFloatTexture2D(int width, int height, int channels, const float* topRowFirst);
// The same from rows in GL's order (row 0 at the bottom): uploaded as they are, no flipped copy.
Texture createFloatTexture2DBottomRowFirst(int width, int height, int channels, const float* bottomRowFirst);
Texture createFloatTexture2D(const Image& image);

// GL_TEXTURE_CUBE_MAP, 1 to 4 channels as above, GL_NEAREST, clamped, one level.
Texture createFloatCubeTexture(const CubeMap& cube);

}  // namespace ibl::gl
