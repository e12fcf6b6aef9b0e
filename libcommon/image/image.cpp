#include "image/image.hpp"

namespace ibl {

Image::Image(int w, int h, int c)
    : width(w),
      height(h),
      channels(c),
      pixels(static_cast<std::size_t>(w) * h * c, 0.0f),
      channelNames(defaultChannelNames(c)) {}

int Image::alphaChannel() const {
  for (int c = 0; c < static_cast<int>(channelNames.size()); ++c)
    if (channelNames[c] == "A" || channelNames[c] == "a") return c;
  return -1;
}

std::vector<std::string> defaultChannelNames(int channels) {
  switch (channels) {
    case 1:
      return {"Y"};
    case 2:
      return {"Y", "A"};
    case 3:
      return {"R", "G", "B"};
    case 4:
      return {"R", "G", "B", "A"};
    default: {
      std::vector<std::string> names;
      for (int c = 0; c < channels; ++c) names.push_back("C" + std::to_string(c));
      return names;
    }
  }
}

Image toRgb(Image&& image) {
  if (image.channels == 3 && image.channelNames == defaultChannelNames(3)) return std::move(image);
  Image out(image.width, image.height, 3);
  out.metadata = image.metadata;
  const std::size_t n = image.pixelCount();
  for (std::size_t p = 0; p < n; ++p) {
    const float* src = &image.pixels[p * image.channels];
    float* dst = &out.pixels[p * 3];
    if (image.channels < 3) {
      dst[0] = dst[1] = dst[2] = src[0];
    } else {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  return out;
}

}  // namespace ibl
