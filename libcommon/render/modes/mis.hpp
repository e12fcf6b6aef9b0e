#pragma once
// One mode unit: mis, multiple importance sampling of the environment and the
// BRDF (shaders/render/mis.frag, docs/mis.md): two-sample (n_env of each pass's N,
// then the BRDF's) or one-sample; balance, power or optimal weights; F fixed,
// chosen per BRDF by a short probe (render/montecarlo/mis_allocation) or per pixel
// (render/montecarlo/mis_pixel_allocation). Needs the environment's distribution
// and a BRDF with pdfBRDF.
#include "render/modes/monte_carlo_mode.hpp"

namespace ibl::render {

class MisMode final : public MonteCarloMode {
 public:
  Mode id() const override { return Mode::Mis; }
  bool usesEnvDistribution() const override { return true; }
  void addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const override;
  void readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const override;
  void validate(const RenderSettings& settings) const override;
  bool mayGoNegative(const RenderSettings& settings) const override {
    return settings.heuristic == MisHeuristic::Optimal;
  }
  // per-pixel: PATH.mis-allocation.exr, each pixel's split.
  std::vector<std::string> varianceCompanions(const RenderSettings& settings) const override;
  void writeMetadata(Metadata& metadata, const RenderSettings& settings, const RunFacts& facts) const override;
  // Refuses an allocation that leaves a compensated table's texels unreachable (checkMisAllocation).
  RenderRun render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer) const override;

 protected:
  std::string defines(const RenderSettings& settings) const override;
  void bindModeUniforms(const gl::ShaderProgram& program, const RenderSettings& settings,
                        const MonteCarloInputs& inputs) const override;
  int envSamplesPerPass(const RenderSettings& settings, bool compensatedTable) const override;
  int attachments(const RenderSettings& settings) const override;
  std::unique_ptr<PassResources> prepare(const PrepareInputs& in, RenderSettings& settings,
                                         RenderRun& run) const override;
};

}  // namespace ibl::render
