#pragma once
// The draws of one pass of env-is or mis under the sobol sampler (docs/brdf-render.md,
// "Samplers"). The environment sample list of a draw is one block of M consecutive indices of
// the render's scrambled Sobol sequence, so a draw's environment samples must not straddle a
// multiple of M in their sequence (pass x perPass + s): the pass is split there as well as
// at the draw budget.
#include <cstdint>
#include <vector>

#include "gl/split_passes.hpp"

namespace ibl::render {

struct SobolListDraw {
  gl::IterationRange range;  // pass-local loop iterations
  std::uint32_t listBase;    // sequence index of the list's entry 0 (a multiple of M)
};

// Iterations [0, iterations) of pass `pass` in draws of at most budget, where the environment
// samples are iterations [0, envPerPass) with sequence index pass x envPerPass + s (mod 2^32).
std::vector<SobolListDraw> sobolListDraws(int iterations, int budget, int envPerPass, std::uint32_t pass, int listSize);

}  // namespace ibl::render
