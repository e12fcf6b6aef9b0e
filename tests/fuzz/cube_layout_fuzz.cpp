// The cube-layout metadata reader and the layout checks on image sizes: images
// as an EXR reader hands them over (1..6 channels, sizes up to 48, any string
// metadata) decoded from the input, then what the tools do with them:
// unpackCube for a packed cube, readFaceInto for the six files of the faces
// layout, and the lat-long checks for an image without cube metadata.
//
// Input: one mode byte (bit 0: six face images, bit 1: --sanitize), then images,
// each: width-1, height-1, channels-1 (bytes, reduced modulo), a metadata count,
// per entry a key (0 layout, 1 face order, 2 face, else a string) and a value
// string, then 4-byte floats for the pixels while the input lasts.
#include <cstring>

#include "byte_reader.hpp"
#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/environment_input.hpp"
#include "fuzz_target.hpp"

namespace {

ibl::Image decodeImage(ibl::fuzz::ByteReader& in) {
  const int w = in.range(1, 48), h = in.range(1, 48), c = in.range(1, 6);
  ibl::Image image(w, h, c);
  for (int n = in.range(0, 4); n-- > 0;) {
    const int key = in.byte();
    const std::string name = key == 0   ? ibl::cubemeta::kLayout
                             : key == 1 ? ibl::cubemeta::kFaceOrder
                             : key == 2 ? ibl::cubemeta::kFace
                                        : in.string();
    image.metadata[name] = in.string();
  }
  for (float& v : image.pixels) {
    if (in.atEnd()) break;
    v = in.number();
  }
  return image;
}

bool sameTexels(const ibl::CubeMap& a, const ibl::CubeMap& b) {
  if (a.faceSize != b.faceSize || a.channels != b.channels) return false;
  for (int f = 0; f < ibl::cube::kFaces; ++f)
    if (std::memcmp(a.faces[f].data(), b.faces[f].data(), a.faces[f].size() * sizeof(float)) != 0) return false;
  return true;
}

void fuzzCubeLayout(const std::uint8_t* data, std::size_t size) {
  ibl::fuzz::ByteReader in(data, size);
  const int mode = in.byte();
  try {
    if (mode & 1) {
      ibl::CubeMap cube;
      for (int f = 0; f < ibl::cube::kFaces; ++f) ibl::readFaceInto(cube, decodeImage(in), f, "fuzz_%.exr");
      FUZZ_CHECK(cube.faceSize >= 1);
      return;
    }
    const ibl::Image image = decodeImage(in);
    if (!ibl::isCubeImage(image)) {
      const ibl::LatlongInput latlong = ibl::checkLatlong(image, "fuzz.exr", (mode & 2) != 0);
      FUZZ_CHECK(latlong.rgb.channels == 3 && latlong.rgb.width == 2 * latlong.rgb.height);
      return;
    }
    const ibl::CubeMap cube = ibl::unpackCube(image, "fuzz.exr");
    // Packing what was unpacked, in the same layout, and unpacking again gives the same texels.
    const auto layout = ibl::parseLayout(image.metadata.at(ibl::cubemeta::kLayout));
    FUZZ_CHECK(layout.has_value());
    FUZZ_CHECK(sameTexels(ibl::unpackCube(ibl::packCube(cube, *layout), "again.exr"), cube));
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("cube_layout", fuzzCubeLayout)
