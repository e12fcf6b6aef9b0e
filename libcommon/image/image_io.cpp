#include "image/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace ibl {

namespace fs = std::filesystem;
using namespace OIIO;

namespace {

std::string lowerExtension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string firstLine(std::string message) {
  auto nl = message.find('\n');
  if (nl != std::string::npos) message.resize(nl);
  return message;
}

}  // namespace

const std::vector<std::string>& losslessExrCompressions() {
  static const std::vector<std::string> names{"none", "zip", "zips", "piz", "rle"};
  return names;
}

Image readImage(const fs::path& path) {
  if (!fs::exists(path)) throw ToolError(path.string(), "no such file");
  if (fs::is_directory(path)) throw ToolError(path.string(), "is a folder, not an image");
  auto in = ImageInput::open(path.string());
  if (!in) {
    std::string err = firstLine(OIIO::geterror());
    throw ToolError(path.string(), "cannot read image" + (err.empty() ? std::string() : ": " + err));
  }
  const ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw ToolError(path.string(), "image has no pixels");
  Image image(spec.width, spec.height, spec.nchannels);
  image.channelNames.clear();
  for (int c = 0; c < spec.nchannels; ++c) image.channelNames.push_back(spec.channel_name(c));
  for (const ParamValue& p : spec.extra_attribs)
    if (p.type() == TypeString) image.metadata[p.name().string()] = p.get_string();
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeFloat, image.pixels.data())) {
    std::string err = firstLine(in->geterror());
    throw ToolError(path.string(), "cannot read pixels" + (err.empty() ? std::string() : ": " + err));
  }
  return image;
}

void writeImage(const fs::path& path, const Image& image, const WriteOptions& options) {
  AtomicOutput out(path);
  auto writer = ImageOutput::create(out.tempPath().string());
  if (!writer) throw ToolError(path.string(), "no image writer for this file extension");
  const std::string ext = lowerExtension(path);
  const bool exr = ext == ".exr";
  TypeDesc format = TypeFloat;
  if (exr)
    format = options.half ? TypeHalf : TypeFloat;
  else if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff")
    format = TypeUInt8;
  ImageSpec spec(image.width, image.height, image.channels, format);
  spec.channelnames = image.channelNames.size() == static_cast<std::size_t>(image.channels)
                          ? image.channelNames
                          : defaultChannelNames(image.channels);
  spec.alpha_channel = image.alphaChannel();
  if (exr) spec.attribute("compression", options.compression);
  for (const auto& [key, value] : image.metadata) spec.attribute(key, value);
  if (!writer->open(out.tempPath().string(), spec))
    throw ToolError(path.string(), "cannot create file: " + firstLine(writer->geterror()));
  if (!writer->write_image(TypeFloat, image.pixels.data()))
    throw ToolError(path.string(), "cannot write pixels: " + firstLine(writer->geterror()));
  if (!writer->close()) throw ToolError(path.string(), "cannot finish file: " + firstLine(writer->geterror()));
  writer.reset();
  out.commit();
}

}  // namespace ibl
