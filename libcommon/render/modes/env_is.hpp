#pragma once
// One mode unit: env-is, environment importance sampling from envcdf's table
// through a fresh sample list per draw (shaders/render/env-is.frag). It owns
// --env-list-size, which mis reads too.
#include "render/modes/monte_carlo_mode.hpp"

namespace ibl::render {

class EnvIsMode final : public MonteCarloMode {
 public:
  Mode id() const override { return Mode::EnvIs; }
  bool usesEnvDistribution() const override { return true; }
  void addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const override;
  void readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const override;
  void writeMetadata(Metadata& metadata, const RenderSettings& settings, const RunFacts& facts) const override;
};

// The sample list's keys, for every mode that samples the environment (env-is, mis).
void writeEnvListMetadata(Metadata& metadata, const RenderSettings& settings);

}  // namespace ibl::render
