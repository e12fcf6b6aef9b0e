#pragma once
// `envcdf info`: a distribution's header as text or JSON.
#include <cstdint>
#include <string>

#include "envmap/env_distribution.hpp"

namespace ibl {

std::string envInfoText(const EnvDistributionInfo& info, const std::string& file, std::uint64_t fileBytes);
std::string envInfoJson(const EnvDistributionInfo& info, const std::string& file, std::uint64_t fileBytes);

}  // namespace ibl
