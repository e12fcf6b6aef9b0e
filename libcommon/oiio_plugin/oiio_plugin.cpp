// The OpenImageIO plug-in: every format but EXR (see image/oiio_plugin_api.hpp).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "core/text.hpp"
#include "image/oiio_plugin_api.hpp"

namespace {

using namespace OIIO;
using ibl::firstLine;
using ibl::lowerExtension;

bool readWithOiio(const std::filesystem::path& path, const ibl::OiioSizeCheck& check, ibl::Image& image,
                  std::string& error) {
  auto in = ImageInput::open(path.string());
  if (!in) {
    error = "cannot read image: " + firstLine(OIIO::geterror());
    return false;
  }
  const ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    error = "image has no pixels";
    return false;
  }
  // Before the pixels are allocated: a header may claim any size (HDR, PFM).
  error = check(spec.width, spec.height, spec.nchannels, in->format_name());
  if (!error.empty()) return false;
  image.width = spec.width, image.height = spec.height, image.channels = spec.nchannels;
  image.pixels.assign(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels, 0.0f);
  image.channelNames.clear();
  for (int c = 0; c < spec.nchannels; ++c) image.channelNames.push_back(spec.channel_name(c));
  for (const ParamValue& p : spec.extra_attribs)
    if (p.type() == TypeString) image.metadata[p.name().string()] = p.get_string();
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeFloat, image.pixels.data())) {
    error = "cannot read pixels: " + firstLine(in->geterror());
    return false;
  }
  return true;
}

bool writeWithOiio(const std::filesystem::path& path, const std::filesystem::path& fallback, const ibl::Image& image,
                   std::vector<unsigned char>& bytes, std::string& error) {
  auto writer = ImageOutput::create(path.string());
  if (!writer) {
    error = "no image writer for this file extension";
    return false;
  }
  const std::string ext = lowerExtension(path);
  const bool eightBit = ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff";
  ImageSpec spec(image.width, image.height, image.channels, eightBit ? TypeUInt8 : TypeFloat);
  spec.channelnames = image.channelNames;
  spec.alpha_channel = image.alphaChannel();
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);
  // In memory where the writer can: OpenImageIO's PNG writer ignores a failed write or
  // close of its file (a full disk left a 0-byte PNG), ours are checked by the caller.
  Filesystem::IOVecOutput memory(bytes);
  const bool inMemory = writer->supports("ioproxy");
  if (inMemory) writer->set_ioproxy(&memory);
  if (!writer->open(inMemory ? path.string() : fallback.string(), spec)) {
    error = "cannot create file: " + firstLine(writer->geterror());
    return false;
  }
  if (!writer->write_image(TypeFloat, image.pixels.data())) {
    error = "cannot write pixels: " + firstLine(writer->geterror());
    return false;
  }
  if (!writer->close()) {
    error = "cannot finish file: " + firstLine(writer->geterror());
    return false;
  }
  return true;
}

const ibl::OiioPlugin kPlugin{ibl::kOiioPluginAbi, readWithOiio, writeWithOiio};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ibl::OiioPlugin* brdfibl_oiio_plugin() {
  return &kPlugin;
}
