#include "core/populated_array.hpp"

#include "core/large_page_allocator.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <new>

namespace ibl {

namespace {

using large_pages::kHugePage;

// Small arrays: populated 4 KB pages, as before.
std::shared_ptr<void> allocateSmall(std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return std::shared_ptr<void>(p, [bytes](void* q) { ::munmap(q, bytes); });
}

}  // namespace

std::shared_ptr<void> allocatePopulated(std::size_t bytes) {
  if (bytes < 4 * kHugePage) return allocateSmall(bytes);
  // A 2 MB-aligned mapping advised for transparent huge pages (core/large_page_allocator),
  // then populated. MAP_POPULATE alone fills the page tables but the first write to each
  // 4 KB page still costs a hypervisor exit here; a 2 MB page costs about one.
  static_assert(4 * kHugePage >= large_pages::kThreshold, "the large path must get its own mapping");
  const std::size_t rounded = large_pages::mappedBytes(bytes) - kHugePage;
  void* p = large_pages::allocate(bytes);
  std::shared_ptr<void> memory(p, [bytes](void* q) { large_pages::deallocate(q, bytes); });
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
