#include "cli/step_timer.hpp"

#include <cstdio>
#include <ctime>

namespace ibl {

namespace {

// CPU time of the whole process (every thread, user + system), in seconds.
double processCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

StepTimer::StepTimer(std::string tool, bool enabled)
    : tool_(std::move(tool)), enabled_(enabled), start_(Clock::now()), last_(start_), lastCpu_(processCpuSeconds()) {}

void StepTimer::step(const std::string& what) {
  const auto now = Clock::now();
  const double cpu = processCpuSeconds();
  if (enabled_)
    std::fprintf(stderr, "%s: %7.3f s  %s  (cpu %.3f s)\n", tool_.c_str(),
                 std::chrono::duration<double>(now - last_).count(), what.c_str(), cpu - lastCpu_);
  last_ = now;
  lastCpu_ = cpu;
}

double StepTimer::totalSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace ibl
