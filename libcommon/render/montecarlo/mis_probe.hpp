#pragma once
// mis's per-pixel probes on the GL context (shaders/render/mis_probe.frag, docs/mis.md): one
// short pass at half the render's resolution (each probe pixel stands for 2 x 2; full size when
// a side is odd or under 64; 4 x 4 past a 64 x 64 render, more past kMisProbeMaxPixels) with its own
// seed and the random sampler, its environment samples
// drawn from the table in its shader, read back as the per-pixel sums that mis_pixel_allocation
// and mis_control_variates turn into the allocation and optimal weights. The render's passes read
// those at the probe's resolution (texel pixel / misProbeScale); spreadToRender writes them out at
// the render's, for --variance's allocation image.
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
// The most probe pixels before the probe's scale doubles (while it divides both sides).
inline constexpr long long kMisProbeMaxPixels = 64 * 64;

// The probe's settings: the render's frame at 1 / misProbeScale its size, kMisPixelProbeSamples
// samples in one pass, the random sampler, a seed of its own per probe (salt).
int misProbeScale(const RenderSettings& settings);
RenderSettings misPixelProbeSettings(const RenderSettings& settings, std::uint32_t salt);

// Probe-resolution values (row 0 at the top) at the render's resolution: each probe pixel's value
// for its scale x scale render pixels.
template <typename T>
std::vector<T> spreadToRender(const std::vector<T>& probe, const RenderSettings& settings) {
  const int scale = misProbeScale(settings), pw = settings.width / scale;
  std::vector<T> out(static_cast<std::size_t>(settings.width) * settings.height);
  for (int y = 0; y < settings.height; ++y)
    for (int x = 0; x < settings.width; ++x)
      out[static_cast<std::size_t>(y) * settings.width + x] =
          probe[static_cast<std::size_t>(y / scale) * pw + x / scale];
  return out;
}

enum class MisProbeKind { Allocation, Control };

// A probe's program, built before the render's clock starts as the render's own program is, and
// drawn once into one pixel: a driver that compiles at the first draw (llvmpipe's JIT) has then
// compiled it too.
gl::ShaderProgram buildMisProbeProgram(const brdf::CompiledBrdf& brdf, const brdf::UploadedBrdfTextures& brdfTextures,
                                       const RenderSettings& settings, const MonteCarloInputs& inputs,
                                       MisProbeKind kind);

// The allocation probe's sums (the mesh, if any, rasterised at the probe's resolution), its
// read-back and pixels in memory.
MisProbeImage runMisAllocationProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                    const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                    const MonteCarloInputs& inputs, std::pmr::memory_resource* memory);

// The control probe's sums for a render whose c_env per probe pixel is envShares (row 0 at the top).
MisControlImage runMisControlProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                   const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                   const MonteCarloInputs& inputs, const std::vector<double>& envShares,
                                   std::pmr::memory_resource* memory);

}  // namespace ibl::render
