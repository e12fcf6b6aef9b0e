#pragma once
// The environment walk (envmap/env_walk.hpp) as the RGBA32UI texture shaders/env/env_walk.glsl
// searches: entry h at texel h, texel k at (k mod W, k / W), W = 2^widthBits; after the n
// entries its guide table, four values a texel. The sobol sampler's environment lists draw their
// texels from it; the uniform fallback gets a one-entry texture it never reads.
#include "envmap/env_distribution.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"

namespace ibl::gl {

class EnvWalkTexture {
 public:
  explicit EnvWalkTexture(const EnvDistribution& dist);
  // Binds the walk to texture unit `unit` and sets ibl_uEnvWalk, ibl_uEnvWalkCount,
  // ibl_uEnvWalkWidthBits and ibl_uEnvWalkGuideBits on the program (in use).
  void bind(const ShaderProgram& program, int unit) const;

 private:
  Texture texture_;
  unsigned count_ = 1;
  int widthBits_ = 0;
  int guideBits_ = 0;
};

}  // namespace ibl::gl
