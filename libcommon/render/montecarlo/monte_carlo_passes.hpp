#pragma once
// The Monte Carlo modes' passes (uniform, env-is, brdf-is, mis, directional):
// each pass draws its samples per pixel in draws under the loop limit, added
// into the accumulation targets (shaders/render/lib/accumulate.glsl); env-is
// and mis take their environment samples from a fresh list per draw.
#include <cstdint>
#include <functional>
#include <optional>

#include "brdf/brdf_textures.hpp"
#include "brdf/compiled_brdf.hpp"
#include "gl/env_sampling.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "image/image.hpp"
#include "render/accumulation.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/montecarlo/env_sample_list.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// What the passes read besides the program: the environment table and the list cache (env-is,
// mis; null otherwise) and the mesh (null for the analytic sphere).
struct MonteCarloInputs {
  const gl::EnvSamplingTextures* envTable = nullptr;
  bool envTableCompensated = false;  // MIS-compensated table (misEnvSamples' rule)
  EnvSampleListCache* envList = nullptr;
  MeshGBuffer* mesh = nullptr;
};

// The inputs of a program that reads no environment sample list (brdf-is's, the probes', which
// draw their own): its passes then draw none.
inline MonteCarloInputs withoutEnvList(MonteCarloInputs inputs) {
  inputs.envList = nullptr;
  return inputs;
}

// Everything a Monte Carlo program reads but the pass number and the mode's own uniforms: frame,
// mesh, BRDF parameters, seed, environment table and list. Leaves the program in use.
void bindMonteCarloInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                          const RenderSettings& settings, const MonteCarloInputs& inputs);

// Readies program for draws at settings' size: in use, the BRDF's textures and the inputs bound,
// the mesh (if any) rasterised at that size.
void readyMonteCarloDraw(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                         const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                         const MonteCarloInputs& inputs);

// Draws program once into one pixel, samples iterations (envPerPass of them from the list), into
// a target of its own: a driver that compiles at the first draw (llvmpipe's JIT) has then
// compiled it, so that a clock started after this times draws, not a compile. bindExtra binds
// what else the program reads. The mesh is left rasterised at 1 x 1.
void warmOnOnePixel(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                    const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                    const MonteCarloInputs& inputs, int attachments, int samples, int envPerPass,
                    const std::function<void()>& bindExtra = {});

// One pass's iterations into target by gl::drawSplit, with ibl_uPass = pass; with a list, a
// fresh one before each draw, whose iterations are at most the list's share (sobol: the list of
// the sequence block that holds the draw's environment samples, envPerPass of them per pass,
// render/montecarlo/sobol_list_draws). Returns the draws.
// listHolds (sobol; null: always draw the list): the block whose list the list target holds,
// kept by the caller over draws where nothing else draws lists: a sobol list depends on its
// block only (within one render), so a draw of that block skips the list pass.
int drawSamples(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program, int iterations, int envPerPass,
                const RenderSettings& settings, std::uint32_t pass, bool clear, const MonteCarloInputs& inputs,
                std::optional<std::uint32_t>* listHolds = nullptr);

// The per-pixel shifts the squares were taken about (Accumulation::shift, shiftBrdf).
struct SampleShifts {
  Image shift;
  Image shiftBrdf;
};

// The sums a Monte Carlo target holds: sum and moments, and with four attachments (two-sample
// mis) each technique's own sum and squares; shifts: what the squares were taken about (null: 0).
Accumulation readAccumulation(const gl::FloatRenderTarget& target, Image background,
                              const SampleShifts* shifts = nullptr);

// settings.passes passes of samplesPerPass iterations each (envPerPass of them environment
// samples) into target (cleared by the first), observed after each; extraSeconds (the mis
// probe's) count into the render seconds. First draws the squares' shifts (each technique's
// first sample of pass 0) and leaves them bound at kShiftUnit, kShiftUnit + 1.
RenderRun runMonteCarloPasses(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program,
                              const RenderSettings& settings, int samplesPerPass, int envPerPass,
                              const MonteCarloInputs& inputs, const Image& background, double extraSeconds,
                              const PassObserver& observer);

}  // namespace ibl::render
