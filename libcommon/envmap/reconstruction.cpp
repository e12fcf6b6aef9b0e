#include "envmap/reconstruction.hpp"

namespace ibl {

std::string reconstructionName(Reconstruction r) {
  return r == Reconstruction::Box ? "box" : "bilinear";
}

std::optional<Reconstruction> parseReconstruction(const std::string& name) {
  for (Reconstruction r : {Reconstruction::Bilinear, Reconstruction::Box})
    if (reconstructionName(r) == name) return r;
  return std::nullopt;
}

std::vector<std::string> reconstructionNames() {
  return {reconstructionName(Reconstruction::Bilinear), reconstructionName(Reconstruction::Box)};
}

}  // namespace ibl
