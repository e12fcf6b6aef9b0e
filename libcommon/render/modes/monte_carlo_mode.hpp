#pragma once
// What the Monte Carlo modes share (uniform, env-is, brdf-is, mis, directional):
// the mode's program, the background, the target and the pass loop of
// render/montecarlo/monte_carlo_passes. A mode adds its #defines, its uniforms
// and, before the passes, its own preparation (mis's allocation probe).
#include <memory>
#include <string>

#include "brdf/brdf_textures.hpp"
#include "gl/program.hpp"
#include "render/modes/render_mode.hpp"
#include "render/montecarlo/monte_carlo_passes.hpp"

namespace ibl::render {

// What a mode's preparation made for its passes (mis's per-pixel allocation and weights):
// alive until the last pass, bound after the shared inputs (program in use).
class PassResources {
 public:
  virtual ~PassResources() = default;
  virtual void bind(const gl::ShaderProgram& program) const = 0;
  // Another program for the passes, with its accumulation targets (mis whose every pixel
  // draws one technique: that technique's own program); null: the mode's.
  virtual const gl::ShaderProgram* passProgram() const { return nullptr; }
  virtual int passAttachments() const { return 0; }
  // Whether the pass program reads environment sample lists (a single technique's program of a
  // mode without the distribution does not: its passes then draw none).
  virtual bool passReadsEnvList() const { return true; }
};

// What a preparation may read: the mode's program, the BRDF and its uploaded textures, the inputs.
struct PrepareInputs {
  const gl::ShaderProgram& program;
  const brdf::CompiledBrdf& brdf;
  const brdf::UploadedBrdfTextures& brdfTextures;
  const MonteCarloInputs& inputs;
};

class MonteCarloMode : public RenderMode {
 public:
  RenderRun render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer) const override;

 protected:
  // More #define lines for the mode's shader.
  virtual std::string defines(const RenderSettings&) const { return {}; }
  // The mode's uniforms after the shared ones (program in use).
  virtual void bindModeUniforms(const gl::ShaderProgram&, const RenderSettings&, const MonteCarloInputs&) const {}
  // Environment samples of a pass's samples (the sobol sampler's list blocks follow them).
  virtual int envSamplesPerPass(const RenderSettings& settings, bool /*compensatedTable*/) const {
    return samplesPerPass(settings);
  }
  // Accumulation targets: sum and moments, or more (two-sample mis).
  virtual int attachments(const RenderSettings&) const { return 2; }
  // Before the mesh's rasterisation and the passes, inside the render seconds: may change the
  // settings the passes use, say what it did in run (its seconds in run.mis.probeSeconds) and
  // return what the passes bind.
  virtual std::unique_ptr<PassResources> prepare(const PrepareInputs&, RenderSettings&, RenderRun&) const {
    return nullptr;
  }
  // Everything the program reads but the pass number: shared inputs, then the mode's.
  void bindInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                  const MonteCarloInputs& inputs) const;
};

}  // namespace ibl::render
