#include "gl/env_sampling.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/random.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"

namespace ibl::gl {

EnvSamplingTextures::EnvSamplingTextures(const EnvDistribution& dist)
    : table_(Texture::create()), faceSize_(dist.info.faceSize), uniform_(dist.info.uniformFallback()) {
  // The fallback still binds a (1 x 1 x 1) texture, so the sampler is never incomplete.
  const int size = uniform_ ? 1 : faceSize_, layers = uniform_ ? 1 : cube::kFaces;
  const AliasCell none{};
  const void* data = uniform_ ? static_cast<const void*>(&none) : static_cast<const void*>(dist.table.data());
  glBindTexture(GL_TEXTURE_2D_ARRAY, table_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA32UI, size, size, layers, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, data);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  checkGlError("creating the " + std::to_string(size) + "x" + std::to_string(size) + "x" + std::to_string(layers) +
               " environment table texture");
}

void EnvSamplingTextures::bind(const ShaderProgram& program, int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, table_.id());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.requireUniform("ibl_uEnvTable"), unit);
  setShapeUniforms(program);
}

void EnvSamplingTextures::setShapeUniforms(const ShaderProgram& program) const {
  glUniform1i(program.uniform("ibl_uEnvFaceSize"), faceSize_);
  glUniform1i(program.uniform("ibl_uEnvUniform"), uniform_ ? 1 : 0);
}

EnvSample sampleEnvCpu(const EnvDistribution& dist, std::uint32_t sample, std::uint32_t seed) {
  const rng::U4 key{0u, 0u, sample, seed};
  const rng::U4 pos = rng::randomBlock(key, 1u);
  return sampleEnv(dist, rng::randomBlock(key, 0u), {rng::unitFloat(pos[0]), rng::unitFloat(pos[1])});
}

std::vector<GpuEnvSample> drawEnvSamples(const EnvDistribution& dist, std::uint32_t count, std::uint32_t seed) {
  if (count == 0) return {};
  const int width = static_cast<int>(std::min<std::uint32_t>(count, 1024));
  const int height = static_cast<int>((count + width - 1) / width);
  const EnvSamplingTextures textures(dist);
  const ShaderProgram program = loadProgram(kFullscreenVertexShader, "env/envcdf_sample.frag");
  const FloatRenderTarget target(width, height);
  const FullscreenTriangle triangle;
  program.use();
  textures.bind(program, 0);
  glUniform1ui(program.requireUniform("uSeed"), seed);
  glUniform1i(program.requireUniform("uWidth"), width);
  glUniform1i(program.requireUniform("uHeight"), height);
  std::vector<GpuEnvSample> out(count);
  for (int pass = 0; pass < 2; ++pass) {
    glUniform1i(program.requireUniform("uOutput"), pass);
    target.bind();
    triangle.draw();
    const std::vector<float> px = target.readRgba();
    for (std::uint32_t s = 0; s < count; ++s) {
      const float* v = &px[std::size_t(s) * 4];
      GpuEnvSample& g = out[s];
      if (pass == 0) {
        g.sample.direction = {v[0], v[1], v[2]};
        g.sample.pdf = v[3];
      } else {
        g.sample.face = static_cast<int>(v[0]);
        g.sample.i = static_cast<int>(v[1]);
        g.sample.j = static_cast<int>(v[2]);
        g.pdfEnvOfDirection = v[3];
      }
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glUseProgram(0);
  return out;
}

}  // namespace ibl::gl
