#pragma once
// What "brightness" the environment distribution is proportional to, per texel.
#include <optional>
#include <string>

namespace ibl {

enum class EnvWeighting { Luminance, Average, Max };

std::string weightingName(EnvWeighting w);  // luminance | average | max
std::optional<EnvWeighting> parseWeighting(const std::string& name);

// The measure of one texel of `channels` values: luminance is Rec.709 Y
// (CONVENTIONS) of the first three channels, average and max are over them;
// a one- or two-channel texel measures its first channel.
inline double texelMeasure(const float* t, int channels, EnvWeighting w) {
  if (channels < 3) return t[0];
  switch (w) {
    case EnvWeighting::Luminance:
      return 0.2126 * t[0] + 0.7152 * t[1] + 0.0722 * t[2];
    case EnvWeighting::Average:
      return (double(t[0]) + t[1] + t[2]) / 3.0;
    case EnvWeighting::Max:
      break;
  }
  return t[0] > t[1] ? (t[0] > t[2] ? t[0] : t[2]) : (t[1] > t[2] ? t[1] : t[2]);
}

}  // namespace ibl
