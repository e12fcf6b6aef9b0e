#pragma once
// mis's per-pixel probes on the GL context (shaders/render/mis_probe.frag, docs/mis.md): one
// short pass at the render's resolution with its own seed and the random sampler, read back
// as the per-pixel sums that mis_pixel_allocation and mis_control_variates turn into the
// render's allocation and optimal weights.
#include "brdf/brdf_textures.hpp"
#include "brdf/compiled_brdf.hpp"
#include "image/image.hpp"
#include "render/montecarlo/mis_control_variates.hpp"
#include "render/montecarlo/mis_pixel_allocation.hpp"
#include "render/montecarlo/monte_carlo_passes.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// Samples per pixel of each probe: half from each technique in the allocation probe.
inline constexpr int kMisPixelProbeSamples = 8;

// The probe's settings: the render's frame, kMisPixelProbeSamples samples in one pass, the
// random sampler, a seed of its own per probe (salt).
RenderSettings misPixelProbeSettings(const RenderSettings& settings, std::uint32_t salt);

// The allocation probe's sums (the mesh, if any, rasterised at the render's resolution).
MisProbeImage runMisAllocationProbe(const brdf::CompiledBrdf& brdf, const brdf::UploadedBrdfTextures& brdfTextures,
                                    const RenderSettings& settings, const MonteCarloInputs& inputs);

// The control probe's sums for a render whose c_env per pixel is envShares (row 0 at the top).
MisControlImage runMisControlProbe(const brdf::CompiledBrdf& brdf, const brdf::UploadedBrdfTextures& brdfTextures,
                                   const RenderSettings& settings, const MonteCarloInputs& inputs,
                                   const std::vector<double>& envShares);

}  // namespace ibl::render
