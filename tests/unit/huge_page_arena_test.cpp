// core/huge_page_arena: mis's probe scratch. Allocations come from the one mapping, front to
// back, until it is full; past it they still succeed (from operator new), never overlapping.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/huge_page_arena.hpp"

TEST(HugePageArena, HandsOutTheMappingThenFallsBack) {
  ibl::HugePageArena arena(ibl::large_pages::kThreshold);
  std::pmr::memory_resource* m = arena.resource();
  const std::size_t block = std::size_t(1) << 20;
  std::vector<std::uintptr_t> at;
  // The mapping holds kThreshold bytes: four 1 MB blocks fit, the fifth and sixth do not.
  for (int i = 0; i < 6; ++i) {
    void* p = m->allocate(block, 64);
    std::memset(p, i + 1, block);  // writable, all of it
    at.push_back(reinterpret_cast<std::uintptr_t>(p));
  }
  for (int i = 1; i < 4; ++i) EXPECT_EQ(at[i], at[i - 1] + block) << "block " << i << " is not the next in the mapping";
  // The first block sits on a huge-page boundary: the whole mapping is advised as one.
  EXPECT_EQ(at[0] % ibl::large_pages::kHugePage, 0u);
  for (int i = 4; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j) {
        EXPECT_TRUE(at[i] + block <= at[j] || at[j] + block <= at[i]) << i << " overlaps " << j;
      }
  for (int i = 0; i < 6; ++i) EXPECT_EQ(reinterpret_cast<unsigned char*>(at[i])[block - 1], i + 1);
}
