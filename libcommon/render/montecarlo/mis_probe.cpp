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

// The probe's draw into a target of `attachments`; returns the read-back images.
std::vector<Image> drawProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                             const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& p,
                             const MonteCarloInputs& inputs, int attachments, const gl::Texture* envShares) {
  program.use();
  brdfTextures.bind(program);
  if (inputs.mesh) inputs.mesh->rasterise(p);
  bindMonteCarloInputs(program, brdf, p, inputs);
  if (envShares) {
    glActiveTexture(GL_TEXTURE0 + kMisAllocationUnit);
    glBindTexture(GL_TEXTURE_2D, envShares->id());
    glUniform1i(program.uniform("ibl_uMisEnvShares"), kMisAllocationUnit);
    glActiveTexture(GL_TEXTURE0);
  }
  gl::FloatRenderTarget target(p.width, p.height, attachments);
  // The allocation probe takes half its samples from the list, the control probe up to all.
  drawSamples(target, program, p.samples, p.samples, p, 0u, true, inputs);
  std::vector<Image> images;
  for (int a = 0; a < attachments; ++a) images.push_back(target.readImage(a));
  return images;
}

}  // namespace

int misProbeScale(const RenderSettings& s) {
  return s.width % 2 == 0 && s.height % 2 == 0 && s.width >= 64 && s.height >= 64 ? 2 : 1;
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
  RenderSettings one = misPixelProbeSettings(settings, 0);
  gl::ShaderProgram program =
      buildModeProgram(brdf, one, std::string("#define ") + define + " 1\n", "render/mis_probe.frag");
  one.width = one.height = 1;
  one.samples = 2;
  const float half = 0.5f;
  const gl::Texture share = gl::createFloatTexture2D(1, 1, 1, &half);
  drawProbe(program, brdf, brdfTextures, one, inputs, allocation ? kAllocationTargets : kControlTargets,
            allocation ? nullptr : &share);
  return program;
}

MisProbeImage runMisAllocationProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                    const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                    const MonteCarloInputs& inputs) {
  const RenderSettings p = misPixelProbeSettings(settings, 0x6d697361u);  // "misa"
  const std::vector<Image> a = drawProbe(program, brdf, brdfTextures, p, inputs, kAllocationTargets, nullptr);
  MisProbeImage probe;
  probe.width = p.width;
  probe.height = p.height;
  probe.pixels.resize(static_cast<std::size_t>(p.width) * p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      MisProbePixel& px = probe.pixels[static_cast<std::size_t>(y) * p.width + x];
      for (int j = 0; j < 11; ++j) px.secondMoment[j] = a[j / 4].at(x, y, j % 4);
      px.samples = a[2].at(x, y, 3);
      for (int h = 0; h < 2; ++h) {
        for (int j = 1; j <= 8; ++j) px.envMean[h][j] = a[3 + 2 * h + (j - 1) / 4].at(x, y, (j - 1) % 4);
        px.envMean[h][9] = a[7].at(x, y, h);
        px.sum[h] = a[7].at(x, y, 2 + h);
        px.envMean[h][10] = px.sum[h];  // at c = 1 the environment technique's mean is the pixel's
      }
    }
  return probe;
}

MisControlImage runMisControlProbe(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                   const brdf::UploadedBrdfTextures& brdfTextures, const RenderSettings& settings,
                                   const MonteCarloInputs& inputs, const std::vector<double>& envShares) {
  const RenderSettings p = misPixelProbeSettings(settings, 0x6d697363u);  // "misc"
  std::vector<float> shares(envShares.begin(), envShares.end());
  const gl::Texture shareTexture = gl::createFloatTexture2D(p.width, p.height, 1, shares.data());
  const std::vector<Image> a = drawProbe(program, brdf, brdfTextures, p, inputs, kControlTargets, &shareTexture);
  MisControlImage probe;
  probe.width = p.width;
  probe.height = p.height;
  probe.pixels.resize(static_cast<std::size_t>(p.width) * p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      MisControlPixel& px = probe.pixels[static_cast<std::size_t>(y) * p.width + x];
      px.aEE = a[0].at(x, y, 0);
      px.aEB = a[0].at(x, y, 1);
      px.aBB = a[0].at(x, y, 2);
      px.samples = a[0].at(x, y, 3);
      for (int c = 0; c < 3; ++c) {
        px.bEnv[c] = a[1].at(x, y, c);
        px.bBrdf[c] = a[2].at(x, y, c);
      }
    }
  return probe;
}

}  // namespace ibl::render
