#pragma once
// The render seconds of a pass loop, one clock for every mode: from its start
// (after a glFinish) to the glFinish after the last pass, less the time the
// pass observer took (checkpoints, preview, error log are not the render's).
#include <chrono>

#include "render/render_run.hpp"

namespace ibl::render {

class PassClock {
 public:
  PassClock();  // glFinish, then starts

  // After a pass: glFinish, then the observer with the render seconds so far plus extraSeconds
  // (time spent before the loop that the render owns, the mis probe's). Its own time is left out.
  // No observer: true.
  bool observe(const PassObserver& observer, int passesDone, long long spp, double extraSeconds,
               std::function<Accumulation()> read);
  // The render seconds so far (glFinish first).
  double seconds() const;

 private:
  std::chrono::steady_clock::time_point start_;
  double observerSeconds_ = 0;
};

}  // namespace ibl::render
