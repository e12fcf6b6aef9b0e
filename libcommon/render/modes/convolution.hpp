#pragma once
// One mode unit: convolution, the exact sum over the cube's texels
// (render/convolution/, shaders/render/convolution.frag). Deterministic: no
// seed, no --samples; spp counts the integrand evaluations per pixel (texels
// visited x K^2) and --passes defaults to auto. Owns the --convolution-*,
// --level* and --max-draw-ms options, and refuses them in any other mode.
#include "render/modes/render_mode.hpp"

namespace ibl::render {

class ConvolutionMode final : public RenderMode {
 public:
  Mode id() const override { return Mode::Convolution; }
  long long spp(const RenderSettings& settings, const RunFacts& facts) const override;
  bool takesSamples() const override { return false; }
  std::string defaultPasses() const override { return "auto"; }
  void addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const override;
  void readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const override;
  void validate(const RenderSettings& settings) const override;
  void writeMetadata(Metadata& metadata, const RenderSettings& settings, const RunFacts& facts) const override;
  RenderRun render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer) const override;
};

}  // namespace ibl::render
