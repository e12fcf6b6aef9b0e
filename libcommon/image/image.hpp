#pragma once
// A float image in memory: interleaved channels, row 0 at the top (as EXR and
// CONVENTIONS store it), plus string metadata carried to and from files.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/large_page_allocator.hpp"

namespace ibl {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  PixelBuffer pixels;                           // width * height * channels (large: huge pages)
  std::vector<std::string> channelNames;        // e.g. R G B A
  std::map<std::string, std::string> metadata;  // string attributes (ibl:* and others)

  Image() = default;
  Image(int w, int h, int c);

  std::size_t index(int x, int y, int c = 0) const { return (static_cast<std::size_t>(y) * width + x) * channels + c; }
  float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
  float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }
  std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
  int alphaChannel() const;  // -1 when none
};

// Default channel names for a channel count: Y, YA, RGB, RGBA, then Cn.
std::vector<std::string> defaultChannelNames(int channels);

// The image reduced or extended to RGB: one channel is replicated, the first
// three channels are kept otherwise (alpha and extra channels are dropped).
// An image that is already R, G, B is moved, not copied.
Image toRgb(Image&& image);

}  // namespace ibl
