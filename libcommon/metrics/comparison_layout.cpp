#include "metrics/comparison_layout.hpp"

#include <algorithm>

namespace ibl {

namespace {

int channelNamed(const Image& image, const std::string& name) {
  const auto it = std::find(image.channelNames.begin(), image.channelNames.end(), name);
  return it == image.channelNames.end() ? -1 : static_cast<int>(it - image.channelNames.begin());
}

std::string describe(const Image& image, const std::vector<int>& channels) {
  std::string s = std::to_string(channels.size()) + " colour channel" + (channels.size() == 1 ? "" : "s");
  s += " (";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const int c = channels[i];
    s += (i ? " " : "") +
         (c < static_cast<int>(image.channelNames.size()) ? image.channelNames[c] : "C" + std::to_string(c));
  }
  return s + ")";
}

}  // namespace

std::vector<int> colourChannels(const Image& image) {
  const int r = channelNamed(image, "R"), g = channelNamed(image, "G"), b = channelNamed(image, "B");
  if (r >= 0 && g >= 0 && b >= 0) return {r, g, b};
  const int alpha = image.alphaChannel();
  std::vector<int> channels;
  for (int c = 0; c < image.channels && channels.size() < 3; ++c)
    if (c != alpha) channels.push_back(c);
  return channels;
}

ComparisonLayout planComparison(const Image& test, const Image& reference, bool maskByReferenceAlpha) {
  if (test.width != reference.width || test.height != reference.height)
    throw ComparisonError("size mismatch: test is " + std::to_string(test.width) + " x " + std::to_string(test.height) +
                          ", reference is " + std::to_string(reference.width) + " x " +
                          std::to_string(reference.height));
  ComparisonLayout layout;
  layout.testChannels = colourChannels(test);
  layout.referenceChannels = colourChannels(reference);
  if (layout.testChannels.empty() || layout.testChannels.size() != layout.referenceChannels.size())
    throw ComparisonError("channel mismatch: test has " + describe(test, layout.testChannels) + ", reference has " +
                          describe(reference, layout.referenceChannels));
  for (int c : layout.referenceChannels)
    layout.names.push_back(c < static_cast<int>(reference.channelNames.size()) ? reference.channelNames[c]
                                                                               : "C" + std::to_string(c));
  if (maskByReferenceAlpha) {
    layout.maskChannel = reference.alphaChannel();
    if (layout.maskChannel < 0) throw ComparisonError("--mask alpha: the reference has no alpha channel", true);
  }
  return layout;
}

}  // namespace ibl
