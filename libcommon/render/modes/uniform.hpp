#pragma once
// One mode unit: the uniform mode: uniform directions on the hemisphere about N (shaders/render/uniform.frag).
// It reads neither the environment's distribution nor options of its own.
#include "render/modes/monte_carlo_mode.hpp"

namespace ibl::render {

class UniformMode final : public MonteCarloMode {
 public:
  Mode id() const override { return Mode::Uniform; }
};

}  // namespace ibl::render
