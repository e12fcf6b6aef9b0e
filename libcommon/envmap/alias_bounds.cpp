#include "envmap/alias_bounds.hpp"

#include <algorithm>
#include <cstring>

#include "envmap/alias_cell.hpp"

namespace ibl {

static_assert(sizeof(AliasCell) == 16 && offsetof(AliasCell, alias) == 0, "the alias is a cell's first u32");

// A branch-free maximum the compiler vectorizes; the AVX2 clone (chosen at load time
// where the CPU has it) runs at memory speed, the SSE2 one takes about as long as the hash.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
std::uint32_t
largestAlias(const char* cells, std::size_t count) {
  std::uint32_t largest = 0;
  for (std::size_t k = 0; k < count; ++k) {
    std::uint32_t alias;
    std::memcpy(&alias, cells + k * sizeof(AliasCell), sizeof alias);
    largest = std::max(largest, alias);
  }
  return largest;
}

}  // namespace ibl
