#pragma once
// The cells of an alias table, either built in memory or mapped read-only from
// a cache file: mapping a 400 MB table costs a tenth of reading it into fresh
// memory (no copy, no page zeroing), which is what makes loading faster than
// building.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>

#include "core/populated_array.hpp"
#include "envmap/alias_cell.hpp"

namespace ibl {

class AliasCells {
 public:
  AliasCells() = default;
  // Takes over built cells without copying.
  explicit AliasCells(const PopulatedArray<AliasCell>& cells);
  // count cells at byte offset of the file (offset a multiple of 4); throws ToolError naming it.
  static AliasCells mapFile(const std::filesystem::path& path, std::size_t offset, std::size_t count);

  const AliasCell* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const AliasCell& operator[](std::size_t k) const { return data_[k]; }
  const AliasCell* begin() const { return data_; }
  const AliasCell* end() const { return data_ + size_; }
  operator std::span<const AliasCell>() const { return {data_, size_}; }

 private:
  std::shared_ptr<const void> mapping_;  // unmaps when the last copy goes
  const AliasCell* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ibl
