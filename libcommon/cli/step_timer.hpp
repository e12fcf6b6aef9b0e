#pragma once
// --verbose timing of a tool's steps, printed to stderr as `tool: 0.123 s  what  (cpu 0.2 s)`:
// wall time, then the CPU time of all the process's threads (user + system) in that step,
// which other jobs' load on a shared machine disturbs far less.
#include <chrono>
#include <string>

namespace ibl {

class StepTimer {
 public:
  StepTimer(std::string tool, bool enabled);
  // Prints the time since the previous step (or construction) when enabled.
  void step(const std::string& what);
  double totalSeconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string tool_;
  bool enabled_;
  Clock::time_point start_, last_;
  double lastCpu_ = 0;
};

}  // namespace ibl
