#pragma once
// Ctrl-C (SIGINT) and SIGTERM (what batch schedulers send before killing a
// job) as a flag a long loop polls between units of work, so it can save what
// it has and exit instead of losing it. The handler only stores the signal
// number (async-signal-safe); a second signal while the first is pending
// restores the default action and re-raises it, so an impatient second Ctrl-C
// still ends the process at once.
#include <csignal>

namespace ibl {

class InterruptGuard {
 public:
  InterruptGuard();  // installs the handlers; the previous ones come back on destruction
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// The signal received since the guard was installed (SIGINT, SIGTERM), or 0.
int pendingInterrupt();
// The shell's exit code for a process ended by that signal: 128 + signal (130 for SIGINT, 143 for SIGTERM).
inline int interruptExitCode(int signal) {
  return 128 + signal;
}
// "SIGINT", "SIGTERM".
const char* interruptName(int signal);

}  // namespace ibl
