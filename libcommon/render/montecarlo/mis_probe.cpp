#include "render/montecarlo/mis_probe.hpp"

#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "render/render_program.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

namespace {

// mis_probe.frag's outputs: the allocation probe's eight (GL 4.1's least GL_MAX_DRAW_BUFFERS), the control's three.
constexpr int kAllocationTargets = 8, kControlTargets = 3;
static_assert(kMisPixelProbeSamples % 4 == 0,
              "each half of the allocation probe needs as many draws of each technique");

// A probe's read-back attachments in one block: GL's row order (row 0 at the bottom), RGBA.
class ProbeReadback {
 public:
  ProbeReadback(const gl::FloatRenderTarget& target, std::pmr::memory_resource* memory)
      : w_(target.width()),
        h_(target.height()),
        values_(static_cast<std::size_t>(target.attachments()) * w_ * h_ * 4, memory) {
    for (int a = 0; a < target.attachments(); ++a)
      target.readGlRows(a, values_.data() + static_cast<std::size_t>(a) * w_ * h_ * 4);
  }
  // Channel c of attachment a at (x, y), row 0 at the top.
  double at(int a, int x, int y, int c) const {
    return values_[((static_cast<std::size_t>(a) * h_ + (h_ - 1 - y)) * w_ + x) * 4 + c];
  }

 private:
  int w_, h_;
  std::pmr::vector<float> values_;
};

// Binds the render's c_env per probe pixel for the control probe (program in use).
void bindEnvShares(const gl::ShaderProgram& program, const gl::Texture& envShares) {
  glActiveTexture(GL_TEXTURE0 + kMisAllocationUnit);
  glBindTexture(GL_TEXTURE_2D, envShares.id());
  glUniform1i(program.uniform("ibl_uMisEnvShares"), kMisAllocationUnit);
  glActiveTexture(GL_TEXTURE0);
}

// The probe's draw into a target of `attachments`, read back.
ProbeReadback drawProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                        const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& p,
                        const MonteCarloInputs& inputs, int attachments, const gl::Texture* envShares,
                        std::pmr::memory_resource* memory) {
  // The probes draw their environment samples from the table themselves (mis_probe.frag): no
  // list, and bindMonteCarloInputs binds the table the program reads.
  const MonteCarloInputs direct = withoutEnvList(inputs);
  readyMonteCarloDraw(program, brdf, brdfTextures, p, direct);
  if (envShares) bindEnvShares(program, *envShares);
  gl::FloatRenderTarget target(p.width, p.height, attachments);
  drawSamples(target, program, p.samples, p.samples, p, 0u, true, direct);
  return ProbeReadback(target, memory);
}

}  // namespace

int misProbeScale(const RenderSettings& s) {
  if (s.width % 2 != 0 || s.height % 2 != 0 || s.width < 64 || s.height < 64) return 1;
  // Half size up to a 64 x 64 render; a quarter beyond (one allocation per 4 x 4 tile: the half
  // cost more than 5% of a 256-spp render at 128 x 128, bench/mis_probe_cost.sh), and past
  // kMisProbeMaxPixels probe pixels a power of two more, so its cost stops growing.
  const auto divides = [&](int k) { return s.width % k == 0 && s.height % k == 0; };
  const auto pixelsAt = [&](int k) { return static_cast<long long>(s.width / k) * (s.height / k); };
  int scale = pixelsAt(1) > 64 * 64 && divides(4) ? 4 : 2;
  while (pixelsAt(scale) > kMisProbeMaxPixels && divides(2 * scale)) scale *= 2;
  return scale;
}

RenderSettings misPixelProbeSettings(const RenderSettings& settings, std::uint32_t salt) {
  RenderSettings p = settings;
  p.width = settings.width / misProbeScale(settings);
  p.height = settings.height / misProbeScale(settings);
  p.samples = kMisPixelProbeSamples;
  p.passes = 1;
  p.misSampling = MisSampling::TwoSample;
  p.sampler = Sampler::Random;  // the probe is an estimate apart: any sampler serves, random needs no blocks
  p.seed = settings.seed ^ salt;
  return p;
}

gl::ShaderProgram buildMisProbeProgram(const brdf::CompiledBrdf& brdf, const brdf::UploadedBrdfTextures& brdfTextures,
                                       const RenderSettings& settings, const MonteCarloInputs& inputs,
                                       MisProbeKind kind) {
  const bool allocation = kind == MisProbeKind::Allocation;
  const char* define = allocation ? "IBL_MIS_PROBE_ALLOCATION" : "IBL_MIS_PROBE_CONTROL";
  const RenderSettings probe = misPixelProbeSettings(settings, 0);
  gl::ShaderProgram program =
      buildModeProgram(brdf, probe, std::string("#define ") + define + " 1\n", "render/mis_probe.frag");
  const float half = 0.5f;
  const gl::Texture share = gl::createFloatTexture2D(1, 1, 1, &half);
  warmOnOnePixel(program, brdf, brdfTextures, probe, withoutEnvList(inputs),
                 allocation ? kAllocationTargets : kControlTargets, 2, 2, [&] {
                   if (!allocation) bindEnvShares(program, share);
                 });
  return program;
}

MisProbeImage runMisAllocationProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                    const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                    const MonteCarloInputs& inputs, std::pmr::memory_resource* memory) {
  const RenderSettings p = misPixelProbeSettings(settings, 0x6d697361u);  // "misa"
  const ProbeReadback a = drawProbe(program, brdf, brdfTextures, p, inputs, kAllocationTargets, nullptr, memory);
  MisProbeImage probe{p.width, p.height, std::pmr::vector<MisProbePixel>(memory)};
  probe.pixels.resize(static_cast<std::size_t>(p.width) * p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      MisProbePixel& px = probe.pixels[static_cast<std::size_t>(y) * p.width + x];
      for (int j = 0; j < 11; ++j) px.secondMoment[j] = a.at(j / 4, x, y, j % 4);
      px.samples = a.at(2, x, y, 3);
      for (int h = 0; h < 2; ++h) {
        for (int j = 1; j <= 8; ++j) px.envMean[h][j] = a.at(3 + 2 * h + (j - 1) / 4, x, y, (j - 1) % 4);
        px.envMean[h][9] = a.at(7, x, y, h);
        px.sum[h] = a.at(7, x, y, 2 + h);
        px.envMean[h][10] = px.sum[h];  // at c = 1 the environment technique's mean is the pixel's
      }
    }
  return probe;
}

MisControlImage runMisControlProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                   const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                   const MonteCarloInputs& inputs, const std::vector<double>& envShares,
                                   std::pmr::memory_resource* memory) {
  const RenderSettings p = misPixelProbeSettings(settings, 0x6d697363u);  // "misc"
  const std::pmr::vector<float> shares(envShares.begin(), envShares.end(), memory);
  const gl::Texture shareTexture = gl::createFloatTexture2D(p.width, p.height, 1, shares.data());
  const ProbeReadback a = drawProbe(program, brdf, brdfTextures, p, inputs, kControlTargets, &shareTexture, memory);
  MisControlImage probe{p.width, p.height, std::pmr::vector<MisControlPixel>(memory)};
  probe.pixels.resize(static_cast<std::size_t>(p.width) * p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      MisControlPixel& px = probe.pixels[static_cast<std::size_t>(y) * p.width + x];
      px.aEE = a.at(0, x, y, 0);
      px.aEB = a.at(0, x, y, 1);
      px.aBB = a.at(0, x, y, 2);
      px.samples = a.at(0, x, y, 3);
      for (int c = 0; c < 3; ++c) {
        px.bEnv[c] = a.at(1, x, y, c);
        px.bBrdf[c] = a.at(2, x, y, c);
      }
    }
  return probe;
}

}  // namespace ibl::render
