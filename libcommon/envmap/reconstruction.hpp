#pragma once
// Which function of a lat-long map a cube texel averages (docs/conventions.md,
// "Resampling"): the map's bilinear reconstruction, or the map as piecewise
// constant, each texel a constant over its exact cell. Cube files name it in
// brdfibl:reconstruction; a file without the attribute is bilinear (what every
// cube was before the choice existed).
#include <optional>
#include <string>
#include <vector>

namespace ibl {

enum class Reconstruction { Bilinear, Box };

inline const std::string kReconstructionKey = "brdfibl:reconstruction";

std::string reconstructionName(Reconstruction r);
std::optional<Reconstruction> parseReconstruction(const std::string& name);
// Every name, for command-line checks and messages.
std::vector<std::string> reconstructionNames();

}  // namespace ibl
