#pragma once
// One mode unit: directional, one directional light and no environment
// (shaders/render/directional.frag). Deterministic: one evaluation per pass,
// whatever --samples says. Owns --light-dir and --light-irradiance.
#include <glm/vec3.hpp>

#include "render/modes/monte_carlo_mode.hpp"

namespace ibl::render {

class DirectionalMode final : public MonteCarloMode {
 public:
  Mode id() const override { return Mode::Directional; }
  bool usesEnvironment() const override { return false; }
  int samplesPerPass(const RenderSettings&) const override { return 1; }
  bool takesSampler() const override { return false; }
  void addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const override;
  void readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const override;
  void writeMetadata(Metadata& metadata, const RenderSettings& settings, const RunFacts& facts) const override;

 protected:
  void bindModeUniforms(const gl::ShaderProgram& program, const RenderSettings& settings,
                        const MonteCarloInputs& inputs) const override;
};

// The light: the unit direction toward it (world).
glm::vec3 directionalLightDirection(const RenderSettings& settings);

}  // namespace ibl::render
