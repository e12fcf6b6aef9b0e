#pragma once
// The GL side of environment sampling: the envcdf table as the RGBA32UI
// texture array shaders/env/env_sampling.glsl reads, and a driver for the
// sampling shader that envcdf sample and the tests use.
#include <cstdint>
#include <vector>

#include "envmap/env_distribution.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"

namespace ibl::gl {

class EnvSamplingTextures {
 public:
  explicit EnvSamplingTextures(const EnvDistribution& dist);
  // Binds the table to texture unit `unit` and sets ibl_uEnvTable, ibl_uEnvFaceSize, ibl_uEnvUniform
  // on the program (which must be in use).
  void bind(const ShaderProgram& program, int unit) const;
  // Only ibl_uEnvFaceSize and ibl_uEnvUniform (what ibl_pdfEnvOfTexel reads), where the program has them.
  void setShapeUniforms(const ShaderProgram& program) const;

 private:
  Texture table_;
  int faceSize_;
  bool uniform_;
};

// The CPU twin's key for sample s: (pixel 0, pass 0, sample s, seed); block 0 gives
// the texel bits and block 1 the position (as shaders/env/envcdf_sample.frag draws).
EnvSample sampleEnvCpu(const EnvDistribution& dist, std::uint32_t sample, std::uint32_t seed);

struct GpuEnvSample {
  EnvSample sample;
  float pdfEnvOfDirection = 0;  // pdfEnv(sample.direction) evaluated on the GPU
};

// Draws samples 0..count-1 with shaders/env/envcdf_sample.frag; needs a current context.
std::vector<GpuEnvSample> drawEnvSamples(const EnvDistribution& dist, std::uint32_t count, std::uint32_t seed);

}  // namespace ibl::gl
