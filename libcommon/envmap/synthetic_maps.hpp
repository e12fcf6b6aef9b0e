#pragma once
// The shipped synthetic environment maps (envmaps/*.exr), generated here so the
// files can be rebuilt and checked: each texel is the average of an analytic
// radiance function over the texel (8 x 8 sub-samples), so small features
// such as the sun keep their energy at any resolution.
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl {

struct SyntheticMapInfo {
  std::string name;
  std::string description;
};

const std::vector<SyntheticMapInfo>& syntheticMaps();

// Lat-long RGB map of the given width (height = width / 2). Throws ToolError for an unknown name.
Image makeSyntheticMap(const std::string& name, int width);

}  // namespace ibl
