// EXR files as the tools take them: OpenEXR's header and pixel decoding behind
// readExrBytes (scan-line files through image/exr_scanline_decoder, which must
// give OpenEXR's pixels bit for bit wherever it decodes, and decode nothing that
// OpenEXR refuses: checked on every input against readExrBytesWithOpenExr), then the decisions that follow from the
// header: a cube file (cube-layout metadata, layout size checks) is unpacked, anything else goes through the lat-long
// checks, as environment inputs do.
//
// readExrBytes bounds what a header can make OpenEXR and the reader allocate by the
// file's size (image/exr_header_check); OpenEXR's own limit on image and tile sizes,
// at 1024, only keeps single executions fast where a compression could justify more
// (a few kilobytes of DWA can hold hundreds of megabytes).
#include <OpenEXR/ImfHeader.h>

#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "envmap/cube_layout.hpp"
#include "envmap/environment_input.hpp"
#include "fuzz_target.hpp"
#include "image/exr_io.hpp"

namespace {

void checkFastDecoderAgrees(std::span<const char> bytes) {
  std::optional<ibl::Image> fast;
  try {
    fast = ibl::readExrBytesFast(bytes, "fuzz.exr", 1);
  } catch (const ibl::ToolError&) {
    return;  // refused by the header checks, before either decoder
  }
  if (!fast) return;  // declined: readExrBytes is OpenEXR's reader alone
  std::optional<ibl::Image> reference;
  try {
    reference = ibl::readExrBytesWithOpenExr(bytes, "fuzz.exr");
  } catch (const ibl::ToolError&) {
  }
  FUZZ_CHECK(reference.has_value());
  FUZZ_CHECK(fast->width == reference->width && fast->height == reference->height &&
             fast->channels == reference->channels && fast->channelNames == reference->channelNames &&
             fast->metadata == reference->metadata);
  FUZZ_CHECK(std::memcmp(fast->pixels.data(), reference->pixels.data(), fast->pixels.size() * sizeof(float)) == 0);
}

void fuzzExrImage(const std::uint8_t* data, std::size_t size) {
  static const bool limited = [] {
    Imf::Header::setMaxImageSize(1024, 1024);
    Imf::Header::setMaxTileSize(1024, 1024);
    return true;
  }();
  (void)limited;
  checkFastDecoderAgrees({reinterpret_cast<const char*>(data), size});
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
