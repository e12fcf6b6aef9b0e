// core/limits (checked before allocating, lifted by --allow-huge), core/interrupt
// (the flag a signal sets), and the checkpoint naming and completeness marks.
#include <gtest/gtest.h>

#include <csignal>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/limits.hpp"
#include "render/session/convergence.hpp"
#include "render/session/render_limits.hpp"

using namespace ibl;

namespace {

struct HugeReset {
  ~HugeReset() { limits::allowHuge(false); }
};

}  // namespace

TEST(Limits, AtTheMaximumPassesAboveItIsAUsageErrorNamingTheOverride) {
  HugeReset reset;
  EXPECT_NO_THROW(limits::check(limits::kFaceSize, 8192, "--face-size 8192"));
  try {
    limits::check(limits::kFaceSize, 8193, "--face-size 8193", "in.exr");
    FAIL() << "8193 passed";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exitCode(), kExitUsage);
    EXPECT_EQ(e.file(), "in.exr");
    const std::string what = e.what();
    EXPECT_NE(what.find("--face-size 8193 is above the cube face size limit 8192"), std::string::npos) << what;
    EXPECT_NE(what.find("--allow-huge"), std::string::npos) << what;
  }
  limits::allowHuge(true);
  EXPECT_NO_THROW(limits::check(limits::kFaceSize, 1u << 20, "--face-size"));
}

TEST(Limits, RenderSettingsEachLimit) {
  HugeReset reset;
  render::RenderSettings s;
  EXPECT_NO_THROW(render::checkRenderLimits(s));
  const auto refused = [](render::RenderSettings t) {
    try {
      render::checkRenderLimits(t);
    } catch (const ToolError&) {
      return true;
    }
    return false;
  };
  render::RenderSettings t = s;
  t.width = 16385, t.height = 1;
  EXPECT_TRUE(refused(t));
  t.width = 8192, t.height = 8192;
  EXPECT_FALSE(refused(t));
  t.height = 8193;
  EXPECT_TRUE(refused(t));
  t = s;
  t.samples = 1 << 20;
  EXPECT_FALSE(refused(t));
  t.samples = (1 << 20) + 2;
  EXPECT_TRUE(refused(t));
  t = s;
  t.passes = 1 << 16;
  t.samples = 256;  // 2^24 samples per pixel: the most the float32 count holds exactly
  EXPECT_FALSE(refused(t));
  t.samples = 258;
  EXPECT_TRUE(refused(t));
  t = s;
  t.mode = render::Mode::Directional;  // one evaluation per pass whatever --samples says
  t.samples = 1 << 22;
  EXPECT_FALSE(refused(t));
  limits::allowHuge(true);
  t = s;
  t.width = t.height = 100000;
  EXPECT_FALSE(refused(t));
}

TEST(Interrupt, SignalSetsTheFlagAndTheGuardRestoresTheHandler) {
  {
    const InterruptGuard guard;
    EXPECT_EQ(pendingInterrupt(), 0);
    std::raise(SIGTERM);  // handled: the process goes on
    EXPECT_EQ(pendingInterrupt(), SIGTERM);
    EXPECT_EQ(interruptExitCode(SIGTERM), 143);
    EXPECT_EQ(interruptExitCode(SIGINT), 130);
  }
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

TEST(Convergence, CheckpointNameAndMarks) {
  EXPECT_EQ(render::checkpointPath("out/a"), "out/a.checkpoint.exr");
  EXPECT_EQ(render::checkpointPath("out/a.exr"), "out/a.checkpoint.exr");
  EXPECT_EQ(render::checkpointPath("out/a.PNG"), "out/a.checkpoint.exr");
  std::map<std::string, std::string> m;
  render::markIncomplete(m, 10, "checkpoint");
  EXPECT_EQ(m["brdfibl:complete"], "false");
  EXPECT_EQ(m["brdfibl:incomplete"], "checkpoint");
  EXPECT_EQ(m["brdfibl:passesPlanned"], "10");
  render::markComplete(m, 10);
  EXPECT_EQ(m["brdfibl:complete"], "true");
  EXPECT_EQ(m.count("brdfibl:incomplete"), 0u);
}
