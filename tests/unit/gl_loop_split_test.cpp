// The driver's loop limit, and the split helper that works around it.
#include <gtest/gtest.h>

#include <cstdint>

#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "gl/loop_probe.hpp"
#include "gl/split_passes.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

bool isLlvmpipe() {
  return test::glContext().info().renderer.find("llvmpipe") != std::string::npos;
}

struct ExpectedSum {
  double count, high, low, draws;
};

// What test/split_sum.frag must add up to over [0, total) in `draws` draws.
ExpectedSum expectedSum(int total, int draws) {
  std::int64_t high = 0, low = 0;
  for (int i = 0; i < total; ++i) {
    high += i >> 12;
    low += i & 63;
  }
  return {double(total), double(high), double(low), double(draws)};
}

// Renders the split sum into a small target and checks every pixel exactly.
void expectSplitSum(int total, int budget) {
  const gl::FloatRenderTarget target(7, 5);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/split_sum.frag");
  gl::SplitOptions options;
  options.budget = budget;
  int callbacks = 0;
  const int draws = gl::drawSplit(target, program, total, options, [&](const gl::IterationRange&) { ++callbacks; });
  EXPECT_EQ(draws, static_cast<int>(gl::splitIterations(total, budget).size()));
  EXPECT_EQ(callbacks, draws);
  const ExpectedSum want = expectedSum(total, draws);
  const auto rgba = target.readRgba();
  for (std::size_t p = 0; p < rgba.size(); p += 4) {
    ASSERT_EQ(rgba[p + 0], want.count) << "pixel " << p / 4 << ": iterations run";
    ASSERT_EQ(rgba[p + 1], want.high) << "pixel " << p / 4 << ": sum of i >> 12";
    ASSERT_EQ(rgba[p + 2], want.low) << "pixel " << p / 4 << ": sum of i & 63";
    ASSERT_EQ(rgba[p + 3], want.draws) << "pixel " << p / 4 << ": draws";
  }
}

}  // namespace

TEST(GlLoopLimit, SingleLongDrawIsExactOrTruncated) {
  test::glContext();
  const gl::LoopProbeResult r = gl::probeLoopLimit(100000);
  RecordProperty("renderer", test::glContext().info().renderer);
  RecordProperty("reached", r.reached);
  RecordProperty("reached_second_loop", r.reachedSecond);
  std::cout << "loop probe on " << test::glContext().info().renderer << ": 100000 requested, first loop ran "
            << r.reached << ", second loop ran " << r.reachedSecond << "\n";
  EXPECT_LE(r.reached, 100000);
  EXPECT_GT(r.reached, 0);
  if (isLlvmpipe()) {
    // Mesa's gallivm limiter: 65535 iterations, and they are shared by every
    // loop of the invocation, so the second loop hardly runs.
    EXPECT_EQ(r.reached, 65535);
    EXPECT_TRUE(r.truncated());
    EXPECT_LT(r.reachedSecond, 100);
  }
}

TEST(GlLoopLimit, ShortLoopsAreExact) {
  test::glContext();
  const gl::LoopProbeResult r = gl::probeLoopLimit(gl::kDefaultIterationBudget / 2);
  EXPECT_EQ(r.reached, r.requested);
  EXPECT_EQ(r.reachedSecond, r.requested);
}

TEST(GlSplitPasses, RangesCoverEverythingOnce) {
  EXPECT_TRUE(gl::splitIterations(0, 10).empty());
  EXPECT_EQ(gl::splitIterations(25, 10), (std::vector<gl::IterationRange>{{0, 10}, {10, 10}, {20, 5}}));
  EXPECT_EQ(gl::splitIterations(20, 10), (std::vector<gl::IterationRange>{{0, 10}, {10, 10}}));
  EXPECT_EQ(gl::splitIterations(3, 10), (std::vector<gl::IterationRange>{{0, 3}}));
  EXPECT_THROW(gl::splitIterations(5, 0), ToolError);
}

TEST(GlSplitPasses, LongSumIsExact) {
  test::glContext();
  expectSplitSum(300000, gl::kDefaultIterationBudget);  // 10 draws, the last one short
}

TEST(GlSplitPasses, OddBudgetIsExact) {
  test::glContext();
  expectSplitSum(300000, 12345);
}

TEST(GlSplitPasses, UnsplitDrawIsTruncatedOnLlvmpipe) {
  // The control: with one draw for everything, llvmpipe loses iterations, so
  // LongSumIsExact passes because of the splitting, not by luck.
  test::glContext();
  if (!isLlvmpipe()) GTEST_SKIP() << "only llvmpipe is known to truncate";
  const gl::FloatRenderTarget target(1, 1);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/split_sum.frag");
  gl::SplitOptions options;
  options.budget = 300000;
  EXPECT_EQ(gl::drawSplit(target, program, 300000, options), 1);
  EXPECT_EQ(target.readRgba()[0], 65535.0f);
}

TEST(GlSplitPasses, AddsToTheTargetWithoutClear) {
  test::glContext();
  const gl::FloatRenderTarget target(2, 2);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/split_sum.frag");
  gl::drawSplit(target, program, 100);
  gl::SplitOptions options;
  options.clear = false;
  gl::drawSplit(target, program, 100, options);
  EXPECT_EQ(target.readRgba()[0], 200.0f);
}
