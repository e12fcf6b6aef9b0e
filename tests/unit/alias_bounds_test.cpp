// largestAlias: the one bound a loaded alias table is checked against. Its vectorized
// clones work in chunks, so cells at the very end, at odd alignment and in runs that are
// no multiple of a vector must each be seen.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "envmap/alias_bounds.hpp"
#include "envmap/alias_cell.hpp"

namespace ibl {
namespace {

// count cells at byte offset `shift` of a buffer, every alias 7 but the one at `at`.
std::vector<char> cellsWith(std::size_t count, std::size_t shift, std::size_t at, std::uint32_t alias) {
  std::vector<char> bytes(shift + count * sizeof(AliasCell), 0);
  for (std::size_t k = 0; k < count; ++k) {
    AliasCell c;
    c.alias = k == at ? alias : 7;
    c.thresholdHi = c.thresholdLo = 0xFFFFFFFFu;  // larger than any alias: must not count
    std::memcpy(bytes.data() + shift + k * sizeof c, &c, sizeof c);
  }
  return bytes;
}

TEST(AliasBounds, FindsTheLargestAliasAnywhereAtAnyAlignment) {
  for (std::size_t count : {1u, 3u, 8u, 17u, 1000u})
    for (std::size_t shift : {0u, 1u, 4u, 13u})
      for (std::size_t at : {std::size_t(0), count / 2, count - 1}) {
        const std::vector<char> bytes = cellsWith(count, shift, at, 0xFFFFFFF0u);
        EXPECT_EQ(largestAlias(bytes.data() + shift, count), 0xFFFFFFF0u) << count << " " << shift << " " << at;
      }
}

TEST(AliasBounds, IgnoresTheOtherFieldsAndEmptyRuns) {
  const std::vector<char> bytes = cellsWith(33, 0, 5, 9);
  EXPECT_EQ(largestAlias(bytes.data(), 33), 9u);
  EXPECT_EQ(largestAlias(bytes.data(), 0), 0u);
}

}  // namespace
}  // namespace ibl
