#pragma once
// A std::allocator for big pixel buffers: from 4 MB up, memory comes from its own
// 2 MB-aligned mapping advised for transparent huge pages (the system's THP mode is
// usually "madvise", so plain malloc never gets them). On this project's VMs the
// first write to each fresh 4 KB page costs ~10-15 us (a hypervisor exit), which
// made page faults a third of reading, converting and writing a 2k x 1k map; a
// 2 MB page costs about one such exit. Smaller buffers use operator new as usual.
// Header-only, so the OpenImageIO plugin module (built apart) gets it too.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace ibl {

namespace large_pages {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;
inline constexpr std::size_t kThreshold = 2 * kHugePage;

// The mapping behind a large buffer starts one huge page before it at most; its
// size is recovered from the byte count, so nothing is stored beside the buffer.
inline std::size_t mappedBytes(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage + kHugePage;
}

inline void* allocate(std::size_t bytes) {
  if (bytes < kThreshold) return ::operator new(bytes);
  const std::size_t mapped = mappedBytes(bytes);
  void* base = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (base == MAP_FAILED) throw std::bad_alloc();
  // Keep only the 2 MB-aligned part: unmap the slack before and after it.
  const auto b = reinterpret_cast<std::uintptr_t>(base);
  const std::uintptr_t at = (b + kHugePage - 1) & ~(kHugePage - 1);
  const std::size_t used = mapped - kHugePage;
  if (at > b) ::munmap(base, at - b);
  if (b + mapped > at + used) ::munmap(reinterpret_cast<void*>(at + used), b + mapped - (at + used));
  void* p = reinterpret_cast<void*>(at);
  ::madvise(p, used, MADV_HUGEPAGE);  // advice only: small pages are still correct
  return p;
}

inline void deallocate(void* p, std::size_t bytes) {
  if (bytes < kThreshold) {
    ::operator delete(p);
    return;
  }
  ::munmap(p, mappedBytes(bytes) - kHugePage);
}

}  // namespace large_pages

template <class T>
struct LargePageAllocator {
  using value_type = T;
  LargePageAllocator() = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(large_pages::allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { large_pages::deallocate(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargePageAllocator<U>&) const {
    return true;
  }
};

// Pixels of an image or a cube face.
using PixelBuffer = std::vector<float, LargePageAllocator<float>>;

}  // namespace ibl
