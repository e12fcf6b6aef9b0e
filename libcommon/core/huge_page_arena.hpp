#pragma once
// Scratch memory for a short computation that writes a few MB once (mis's per-pixel probes): one
// mapping advised for transparent huge pages, handed out front to back by a monotonic pmr
// resource, all released together. On this project's VMs the first write to a fresh 4 KB page
// costs about 10 us (large_page_allocator.hpp); a 64 x 64 probe's ~3 MB of read-backs, sums and
// window tables in small pages cost more than its draw. Past the mapping, allocations fall back
// to operator new: slower, never wrong.
#include <algorithm>
#include <cstddef>
#include <memory_resource>

#include "core/large_page_allocator.hpp"

namespace ibl {

class HugePageArena {
 public:
  // bytes: the most the computation is expected to take (rounded up to whole huge pages; only
  // the pages written are ever backed).
  explicit HugePageArena(std::size_t bytes)
      : bytes_(std::max(bytes, large_pages::kThreshold)),
        base_(large_pages::allocate(bytes_)),
        pool_(base_, bytes_, std::pmr::new_delete_resource()) {}
  ~HugePageArena() {
    pool_.release();
    large_pages::deallocate(base_, bytes_);
  }
  HugePageArena(const HugePageArena&) = delete;
  HugePageArena& operator=(const HugePageArena&) = delete;

  std::pmr::memory_resource* resource() { return &pool_; }

 private:
  std::size_t bytes_;
  void* base_;
  std::pmr::monotonic_buffer_resource pool_;
};

}  // namespace ibl
