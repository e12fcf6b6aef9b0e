#include "envmap/env_weighting.hpp"

namespace ibl {

std::string weightingName(EnvWeighting w) {
  switch (w) {
    case EnvWeighting::Luminance:
      return "luminance";
    case EnvWeighting::Average:
      return "average";
    case EnvWeighting::Max:
      break;
  }
  return "max";
}

std::optional<EnvWeighting> parseWeighting(const std::string& name) {
  for (EnvWeighting w : {EnvWeighting::Luminance, EnvWeighting::Average, EnvWeighting::Max})
    if (weightingName(w) == name) return w;
  return std::nullopt;
}

}  // namespace ibl
