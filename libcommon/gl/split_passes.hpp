#pragma once
// Long per-pixel sums split over several draws. A shader loops over
// [uFirst, uFirst + uCount) of the iterations and writes its partial sum;
// the draws add up through GL_ONE, GL_ONE blending in the RGBA32F target.
// This keeps every invocation under the driver's loop limit (see loop_probe)
// and each draw short enough for a GPU watchdog.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/program.hpp"
#include "gl/render_target.hpp"

namespace ibl::gl {

// Iterations per draw by default: half of llvmpipe's 65535-iteration limit.
// The budget counts every loop iteration of an invocation, inner loops included.
inline constexpr int kDefaultIterationBudget = 32768;

struct IterationRange {
  int first = 0;
  int count = 0;
  bool operator==(const IterationRange&) const = default;
};

// Consecutive ranges of at most budget iterations covering [0, total).
std::vector<IterationRange> splitIterations(int total, int budget = kDefaultIterationBudget);

struct SplitOptions {
  int budget = kDefaultIterationBudget;
  std::string firstUniform = "uFirst";
  std::string countUniform = "uCount";
  bool clear = true;  // clear the target to zero first; false adds to what is there
  // Draw into this rectangle of the target (x, y, width, height) instead of all of it.
  std::optional<std::array<int, 4>> viewport;
  // glFlush after each draw. Off for draws meant to run side by side: llvmpipe rasterises each
  // flushed batch on its own, so draws into different tiles share its threads only unflushed.
  bool flushEach = true;
};

// Draws `program` (a full-screen pass built with kFullscreenVertexShader) once
// per range into target, additively. beforeDraw, when given, runs with the
// program in use before each draw (to set per-draw uniforms such as a pass seed).
// Returns the number of draws. Blending is left disabled.
int drawSplit(const FloatRenderTarget& target, const ShaderProgram& program, int totalIterations,
              const SplitOptions& options = {}, const std::function<void(const IterationRange&)>& beforeDraw = {});

}  // namespace ibl::gl
