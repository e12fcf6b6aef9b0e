// Which pixels llvmpipe runs under one loop counter, and how that counter counts: the
// convolution's draw plan (libcommon/render/convolution/convolution_draw_plan) rests on both.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "gl/fullscreen.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"
#include "render/convolution/convolution_draw_plan.hpp"

using namespace ibl;

namespace {

bool isLlvmpipe() {
  return test::glContext().info().renderer.find("llvmpipe") != std::string::npos;
}

struct LaneProbe {
  int heavyX = 0, heavyY = 0, first = 0;
  int heavy2X = -1, heavy2Y = -1, first2 = 0;
  int second = 0;
};

// (x, y) -> (first loop's count, second loop's count) over a 16 x 16 target.
std::vector<float> runLaneProbe(const LaneProbe& p) {
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/lane_probe.frag");
  const gl::FloatRenderTarget target(16, 16);
  const gl::FullscreenTriangle triangle;
  target.clear();
  program.use();
  glUniform2i(program.requireUniform("uHeavy"), p.heavyX, p.heavyY);
  glUniform2i(program.requireUniform("uHeavy2"), p.heavy2X, p.heavy2Y);
  glUniform1i(program.requireUniform("uFirst"), p.first);
  glUniform1i(program.requireUniform("uFirst2"), p.first2);
  glUniform1i(program.requireUniform("uSecond"), p.second);
  triangle.draw();
  return target.readRgba();
}

// Pixels whose second loop ran short.
std::set<std::pair<int, int>> shortPixels(const std::vector<float>& rgba, int second) {
  std::set<std::pair<int, int>> out;
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    if (rgba[i + 1] < second) out.insert({static_cast<int>(rgba[i + 2]), static_cast<int>(rgba[i + 3])});
  return out;
}

}  // namespace

// Measured on llvmpipe (Mesa, AVX-512 host): the pixels sharing a heavy pixel's counter are
// exactly its aligned 4 x 2 block of window coordinates (x in 4 floor(x / 4) + 0..3, y in
// 2 floor(y / 2) + 0..1); the counter advances once per iteration while any lane of the
// block is in the loop (a lane that runs none is charged for the others'), so two lanes of
// 20000 cost 20000, not 40000; a loop of n iterations costs n + 1 (its exit test), and the
// total is 65535. The plan builds on the 4 x 2 block (render::kLaneBlockWidth/Height).
TEST(GlLaneProbe, OneCounterPerAlignedBlockCountingTheBusiestLane) {
  test::glContext();
  if (!isLlvmpipe()) GTEST_SKIP() << "the loop limit is llvmpipe's";
  for (auto [x, y] : {std::pair{5, 6}, std::pair{0, 0}, std::pair{7, 3}, std::pair{12, 9}}) {
    LaneProbe p;
    p.heavyX = x, p.heavyY = y, p.first = 40000, p.second = 30000;
    const auto rgba = runLaneProbe(p);
    std::set<std::pair<int, int>> block;
    for (int dy = 0; dy < render::kLaneBlockHeight; ++dy)
      for (int dx = 0; dx < render::kLaneBlockWidth; ++dx)
        block.insert({x / render::kLaneBlockWidth * render::kLaneBlockWidth + dx,
                      y / render::kLaneBlockHeight * render::kLaneBlockHeight + dy});
    const auto shortOnes = shortPixels(rgba, p.second);
    EXPECT_EQ(shortOnes, block) << "heavy pixel " << x << "," << y;
    for (std::size_t i = 0; i < rgba.size(); i += 4)
      if (shortOnes.count({static_cast<int>(rgba[i + 2]), static_cast<int>(rgba[i + 3])})) {
        EXPECT_EQ(rgba[i + 1], 65535 - 40001) << "the busiest lane's loop and exit test, charged to every lane";
      }
  }
  // Two lanes of one block, 20000 each: the counter sees 20001 (lockstep), so 40000 more fit.
  LaneProbe two;
  two.heavyX = 5, two.heavyY = 6, two.first = 20000, two.heavy2X = 6, two.heavy2Y = 7, two.first2 = 20000;
  two.second = 40000;
  EXPECT_TRUE(shortPixels(runLaneProbe(two), two.second).empty());
  // A loop of n costs n + 1.
  for (int n : {0, 1, 100}) {
    LaneProbe p;
    p.heavyX = 5, p.heavyY = 6, p.first = n, p.second = 65535;
    const auto rgba = runLaneProbe(p);
    for (std::size_t i = 0; i < rgba.size(); i += 4)
      if (rgba[i + 2] == 5 && rgba[i + 3] == 6) {
        EXPECT_EQ(rgba[i + 1], 65535 - (n + 1)) << "first loop of " << n;
      }
  }
}

// How the counter counts nested loops (measured, shaders/test/nested_probe.frag): a loop runs
// one pass per iteration some lane is in plus one exit pass with every lane out, each pass
// costing 1 plus the loops in its body; a loop that no lane enters (its pass's lanes all out,
// behind a continue or a false if) still runs its exit pass, 1 plus its own inner loops' exit
// passes. ConvolutionDrawPlan's costs (nearTexelIterations, farTexelIterations) are this rule
// applied to shaders/render/convolution.frag's texel loop.
TEST(GlLaneProbe, NestedLoopsCostTheirPassesAndTheirUnusedLoopsExits) {
  test::glContext();
  if (!isLlvmpipe()) GTEST_SKIP() << "the loop limit is llvmpipe's";
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/nested_probe.frag");
  const gl::FloatRenderTarget target(1, 1);
  const gl::FullscreenTriangle triangle;
  struct Case {
    int outer, middle, inner, guard, guarded, skip;
  };
  const auto predicted = [](const Case& c) {
    const long long middleExit = 1 + 1, guardedExit = 1;  // exit passes: the middle one's holds the inner's
    const long long middle = c.middle * (1 + (c.inner + 1LL)) + middleExit;
    const long long guarded = c.guard ? c.guarded + 1 : guardedExit;
    const long long taken = (c.outer + (c.skip ? 1 : 0)) / (c.skip ? 2 : 1);  // even v when odd ones continue
    return taken * (1 + middle + guarded) + (c.outer - taken) * (1 + middleExit + guardedExit) +
           (1 + middleExit + guardedExit);
  };
  for (const Case& c :
       {Case{0, 0, 0, 0, 0, 0}, Case{1, 0, 0, 0, 0, 0}, Case{10, 0, 0, 0, 0, 0}, Case{10, 1, 0, 0, 0, 0},
        Case{10, 1, 1, 0, 0, 0}, Case{10, 3, 5, 0, 0, 0}, Case{10, 0, 0, 1, 0, 0}, Case{10, 0, 0, 1, 5, 0},
        Case{10, 0, 0, 0, 5, 0}, Case{10, 3, 5, 1, 5, 1}, Case{40, 30, 40, 1, 7, 1}}) {
    target.clear();
    program.use();
    glUniform1i(program.requireUniform("uOuter"), c.outer);
    glUniform1i(program.requireUniform("uMiddle"), c.middle);
    glUniform1i(program.requireUniform("uInner"), c.inner);
    glUniform1i(program.requireUniform("uGuard"), c.guard);
    glUniform1i(program.requireUniform("uGuarded"), c.guarded);
    glUniform1i(program.requireUniform("uSkip"), c.skip);
    glUniform1i(program.requireUniform("uSecond"), 65535);
    triangle.draw();
    const auto rgba = target.readRgba();
    EXPECT_EQ(65535 - static_cast<long long>(rgba[1]), predicted(c))
        << "outer " << c.outer << " middle " << c.middle << " inner " << c.inner << " guard " << c.guard << " guarded "
        << c.guarded << " skip " << c.skip;
  }
}
