// EXR files as the tools take them: OpenEXR's header and pixel decoding behind
// readExrBytes, then the decisions that follow from the header: a cube file
// (cube-layout metadata, layout size checks) is unpacked, anything else goes
// through the lat-long checks, as environment inputs do.
//
// readExrBytes bounds what a header can make OpenEXR and the reader allocate by the
// file's size (image/exr_header_check); OpenEXR's own limit on image and tile sizes,
// at 1024, only keeps single executions fast where a compression could justify more
// (a few kilobytes of DWA can hold hundreds of megabytes).
#include <OpenEXR/ImfHeader.h>

#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/environment_input.hpp"
#include "fuzz_target.hpp"
#include "image/exr_io.hpp"

namespace {

void fuzzExrImage(const std::uint8_t* data, std::size_t size) {
  static const bool limited = [] {
    Imf::Header::setMaxImageSize(1024, 1024);
    Imf::Header::setMaxTileSize(1024, 1024);
    return true;
  }();
  (void)limited;
  try {
    ibl::Image image = ibl::readExrBytes({reinterpret_cast<const char*>(data), size}, "fuzz.exr");
    FUZZ_CHECK(image.width >= 1 && image.height >= 1 && image.channels >= 1);
    FUZZ_CHECK(image.pixels.size() == image.pixelCount() * image.channels);
    if (ibl::isCubeImage(image))
      ibl::unpackCube(image, "fuzz.exr");
    else
      ibl::checkLatlong(std::move(image), "fuzz.exr", true);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("exr_image", fuzzExrImage)
