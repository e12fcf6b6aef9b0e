#pragma once
// Measures how many loop iterations a fragment shader invocation really runs.
// llvmpipe stops loops early without any error (Mesa's gallivm loop limiter,
// 65535 iterations), which would silently bias any long per-pixel sum; the
// probe shows whether the current driver does that.
namespace ibl::gl {

struct LoopProbeResult {
  int requested = 0;
  int reached = 0;        // iterations the first loop ran
  int reachedSecond = 0;  // a second loop after it, same bound: tells a per-loop limit from a shared one
  bool truncated() const { return reached < requested || reachedSecond < requested; }
};

// One full-screen draw into a 1x1 target of shaders/gl/loop_probe.frag; needs a current Context.
LoopProbeResult probeLoopLimit(int iterations);

}  // namespace ibl::gl
