#include "core/backed_memory.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

#include "core/parallel.hpp"

namespace ibl {

namespace {
constexpr std::size_t kPage = 4096;
// Below this, one thread and the ordinary page faults are as quick.
constexpr std::size_t kWorthSplitting = std::size_t(4) << 20;
}  // namespace

void backMemory(void* p, std::size_t bytes, int threads) {
#ifdef MADV_POPULATE_WRITE
  if (bytes < kWorthSplitting) return;
  // Whole pages inside the buffer only: the pages at its ends may hold other data.
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) / kPage * kPage;
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / kPage * kPage;
  if (end <= begin) return;
  const std::size_t pages = (end - begin) / kPage;
  // Slices of 2 MB (a huge page each where the buffer has them), handed out in order.
  const std::size_t slicePages = (std::size_t(2) << 20) / kPage, slices = (pages + slicePages - 1) / slicePages;
  parallelFor(slices, threads, [&](std::size_t first, std::size_t last) {
    const std::uintptr_t from = begin + first * slicePages * kPage;
    const std::uintptr_t to = std::min<std::uintptr_t>(end, begin + last * slicePages * kPage);
    ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);  // advice: a failure changes nothing
  });
#else
  (void)p, (void)bytes, (void)threads;
#endif
}

}  // namespace ibl
