#include "render/session/render_environment.hpp"

#include "envmap/env_distribution_file.hpp"

namespace ibl::render {

RenderEnvironment loadRenderEnvironment(const std::filesystem::path& path, const std::string& cdfPath,
                                        const std::string& mode, bool sanitize, StepTimer& steps) {
  RenderEnvironment env;
  env.path = path;
  env.input = readEnvironmentCube(path, 0, sanitize, 0);
  env.hash = cubeHash(env.input.cube);
  steps.step("read " + path.string());
  if (!cdfPath.empty()) {
    env.distribution = loadEnvDistributionFor(cdfPath, env.input.cube, path.string(), mode);
    steps.step("loaded " + cdfPath + " (checksum and aliases checked)");
  } else if (modeUsesEnvDistribution(mode)) {
    env.distribution = buildEnvDistribution(env.input.cube, path.string(), {});
    steps.step("built the environment distribution");
  }
  return env;
}

}  // namespace ibl::render
