#pragma once
// The environment walk (envmap/env_walk.hpp) as the RGBA32UI texture shaders/env/env_walk.glsl
// searches: entry h at (h mod W, h / W), W = 2^widthBits. The sobol sampler's environment lists
// draw their texels from it; the uniform fallback gets a one-entry texture it never reads.
#include "envmap/env_distribution.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"

namespace ibl::gl {

class EnvWalkTexture {
 public:
  explicit EnvWalkTexture(const EnvDistribution& dist);
  // Binds the walk to texture unit `unit` and sets ibl_uEnvWalk, ibl_uEnvWalkCount and
  // ibl_uEnvWalkWidthBits on the program (in use).
  void bind(const ShaderProgram& program, int unit) const;

 private:
  Texture texture_;
  unsigned count_ = 1;
  int widthBits_ = 0;
};

}  // namespace ibl::gl
