#include "core/populated_array.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <new>

namespace ibl {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Small arrays: populated 4 KB pages, as before.
std::shared_ptr<void> allocateSmall(std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return std::shared_ptr<void>(p, [bytes](void* q) { ::munmap(q, bytes); });
}

}  // namespace

std::shared_ptr<void> allocatePopulated(std::size_t bytes) {
  if (bytes < 4 * kHugePage) return allocateSmall(bytes);
  // Over-map by one huge page to align the array on a 2 MB boundary, ask for transparent
  // huge pages (the system's THP mode is usually "madvise"), then populate. MAP_POPULATE
  // alone fills the page tables but the first write to each 4 KB page still costs a
  // hypervisor exit here; a 2 MB page costs about one.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  const std::size_t mapped = rounded + kHugePage;
  void* base = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (base == MAP_FAILED) throw std::bad_alloc();
  const auto at = (reinterpret_cast<std::uintptr_t>(base) + kHugePage - 1) & ~(kHugePage - 1);
  void* p = reinterpret_cast<void*>(at);
  std::shared_ptr<void> memory(p, [base, mapped](void*) { ::munmap(base, mapped); });
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without THP the pages are small, still correct
#ifdef MADV_POPULATE_WRITE
  if (::madvise(p, rounded, MADV_POPULATE_WRITE) == 0) return memory;
  if (errno != EINVAL) throw std::bad_alloc();
#endif
  // Kernels before 5.14: touch every page (the memory is zero, so writing zero keeps it so).
  auto* bytesAt = static_cast<volatile char*>(p);
  for (std::size_t k = 0; k < rounded; k += 4096) bytesAt[k] = 0;
  return memory;
}

}  // namespace ibl
