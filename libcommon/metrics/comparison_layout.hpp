#pragma once
// Which channels of two images are compared, and which pixels. Shared by the
// metrics and the diff images so that both look at exactly the same values.
//
// Compared ("colour") channels of an image: R, G, B when channels of those
// names exist; otherwise the first three channels that are not alpha (fewer if
// the image has fewer: a 1-channel image is its single channel, Y+A is Y).
// Alpha (a channel named A) is never compared, and channels past the first
// three colour channels (depth, AOVs of a 5+ channel EXR) are ignored. Both
// images must have the same number of compared channels, matched by position.
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl {

// Why two images cannot be compared (idiff's "size mismatch", exit 3).
// Names the reference when the problem is the reference's alone (no alpha to mask by).
class ComparisonError : public std::runtime_error {
 public:
  explicit ComparisonError(const std::string& what, bool aboutReference = false)
      : std::runtime_error(what), aboutReference_(aboutReference) {}
  bool aboutReference() const { return aboutReference_; }

 private:
  bool aboutReference_;
};

struct ComparisonLayout {
  std::vector<int> testChannels;       // indices into the test image
  std::vector<int> referenceChannels;  // indices into the reference, same order
  std::vector<std::string> names;      // the reference's names of those channels
  int maskChannel = -1;                // reference alpha when masking, else -1

  int channelCount() const { return static_cast<int>(names.size()); }
  // Whether pixel (x, y) takes part: always, unless masked by zero reference alpha.
  bool inMask(const Image& reference, int x, int y) const {
    return maskChannel < 0 || reference.at(x, y, maskChannel) != 0.0f;
  }
};

// The compared channels of one image, as described above.
std::vector<int> colourChannels(const Image& image);

// Throws ComparisonError for different sizes, different compared channel
// counts, or a mask asked of a reference without alpha.
ComparisonLayout planComparison(const Image& test, const Image& reference, bool maskByReferenceAlpha);

}  // namespace ibl
