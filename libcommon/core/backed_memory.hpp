#pragma once
// Fresh memory backed before use, by several threads at once. On this project's
// VMs the first write to a fresh page is a trip to the hypervisor (and the kernel
// zeroes the page meanwhile); std::vector's zero fill makes one thread pay for
// every page of a large buffer. Backing the pages first (MADV_POPULATE_WRITE),
// split over threads, lets the trips overlap; the zero fill then writes memory
// that is already there.
#include <cstddef>
#include <vector>

namespace ibl {

// Asks the kernel to back [p, p + bytes) for writing, in `threads` slices at once
// (threads <= 0: every core). Advice only: nothing happens where the kernel lacks
// MADV_POPULATE_WRITE, and the memory is unchanged either way.
void backMemory(void* p, std::size_t bytes, int threads);

// v.assign(n, T{}) for an empty vector, with its new memory backed by backMemory first.
template <class Vector>
void assignZeroBacked(Vector& v, std::size_t n, int threads) {
  v.clear();
  v.reserve(n);
  backMemory(v.data(), n * sizeof(typename Vector::value_type), threads);
  v.assign(n, typename Vector::value_type{});
}

}  // namespace ibl
