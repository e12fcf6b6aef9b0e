#include "cli/step_timer.hpp"

#include <cstdio>

namespace ibl {

StepTimer::StepTimer(std::string tool, bool enabled)
    : tool_(std::move(tool)), enabled_(enabled), start_(Clock::now()), last_(start_) {}

void StepTimer::step(const std::string& what) {
  const auto now = Clock::now();
  if (enabled_)
    std::fprintf(stderr, "%s: %7.3f s  %s\n", tool_.c_str(), std::chrono::duration<double>(now - last_).count(),
                 what.c_str());
  last_ = now;
}

double StepTimer::totalSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace ibl
