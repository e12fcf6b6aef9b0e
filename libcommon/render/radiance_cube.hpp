#pragma once
// The environment as the renderer's NEAREST cube texture: rgb the radiance (a grey
// map replicated) and, with an environment table, alpha each texel's table
// probability, so env-is and mis get a texel's radiance and pdfEnv from one fetch
// (shaders/env/env_sampling.glsl, ibl_pdfEnvOfTexel). Needs a current GL context.
#include "envmap/cube.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/objects.hpp"

namespace ibl::render {

// dist: null, or a distribution of this cube (same face size; ToolError otherwise).
gl::Texture uploadRadianceCube(const CubeMap& cube, const EnvDistribution* dist);

}  // namespace ibl::render
