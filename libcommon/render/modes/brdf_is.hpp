#pragma once
// One mode unit: the brdf-is mode: the BRDF's own sampleBRDF (shaders/render/brdf-is.frag).
// It reads neither the environment's distribution nor options of its own.
#include "render/modes/monte_carlo_mode.hpp"

namespace ibl::render {

class BrdfIsMode final : public MonteCarloMode {
 public:
  Mode id() const override { return Mode::BrdfIs; }
};

}  // namespace ibl::render
