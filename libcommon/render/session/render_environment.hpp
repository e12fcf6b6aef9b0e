#pragma once
// The environment of a render: the map as a cube (exactly as latlong2cube
// converts it) and, for env-is and mis, envcdf's distribution: read from
// --cdf (refused when built from another map, or compensated outside mis)
// or built in memory.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "cli/step_timer.hpp"
#include "envmap/env_distribution.hpp"
#include "envmap/environment_cube_input.hpp"

namespace ibl::render {

struct RenderEnvironment {
  std::filesystem::path path;
  EnvironmentCube input;
  std::uint64_t hash = 0;  // cubeHash of the cube
  std::optional<EnvDistribution> distribution;
};

// mode: the render mode's name. NaN, Inf or negative texels are refused unless sanitize.
// steps: timed after the map (read and hashed) and after the distribution (read and checked).
RenderEnvironment loadRenderEnvironment(const std::filesystem::path& path, const std::string& cdfPath,
                                        const std::string& mode, bool sanitize, StepTimer& steps);

}  // namespace ibl::render
