#include "gl/llvmpipe_threads.hpp"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace ibl::gl {

int llvmpipeThreads() {
  constexpr int kMaxThreads = 16;
  if (const char* env = std::getenv("LP_NUM_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env) return static_cast<int>(std::clamp<long>(n, 1, kMaxThreads));
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  const int cpus = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
  return std::clamp(cpus, 1, kMaxThreads);
}

}  // namespace ibl::gl
