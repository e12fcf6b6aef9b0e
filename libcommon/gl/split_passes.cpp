#include "gl/split_passes.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"

namespace ibl::gl {

std::vector<IterationRange> splitIterations(int total, int budget) {
  if (total < 0) throw ToolError("", "negative iteration count " + std::to_string(total));
  if (budget < 1) throw ToolError("", "iteration budget must be at least 1, got " + std::to_string(budget));
  std::vector<IterationRange> ranges;
  for (int first = 0; first < total; first += std::min(budget, total - first))
    ranges.push_back({first, std::min(budget, total - first)});
  return ranges;
}

int drawSplit(const FloatRenderTarget& target, const ShaderProgram& program, int totalIterations,
              const SplitOptions& options, const std::function<void(const IterationRange&)>& beforeDraw) {
  const auto ranges = splitIterations(totalIterations, options.budget);
  const GLint firstLoc = program.requireUniform(options.firstUniform.c_str());
  const GLint countLoc = program.requireUniform(options.countUniform.c_str());
  const FullscreenTriangle triangle;
  if (options.clear) target.clear();
  target.bind();
  if (options.viewport) {
    const auto& v = *options.viewport;
    glViewport(v[0], v[1], v[2], v[3]);
  }
  program.use();
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE);
  for (const IterationRange& r : ranges) {
    glUniform1i(firstLoc, r.first);
    glUniform1i(countLoc, r.count);
    if (beforeDraw) beforeDraw(r);
    triangle.draw();
    if (options.flushEach) glFlush();  // hand each draw to the driver on its own: keeps single submissions short
  }
  glDisable(GL_BLEND);
  checkGlError("drawing " + program.name() + " in " + std::to_string(ranges.size()) + " passes");
  return static_cast<int>(ranges.size());
}

}  // namespace ibl::gl
