#pragma once
// A minimal parallel loop over [0, n): contiguous chunks, one per thread.
#include <cstddef>
#include <functional>

namespace ibl {

// threads <= 0 means every core.
int resolveThreadCount(int threads);

// Calls body(begin, end) on disjoint ranges covering [0, n). Exceptions thrown
// by a body are rethrown on the calling thread.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace ibl
