#pragma once
// A whole input file mapped read-only: its bytes come straight from the page
// cache, with no copy into fresh memory (on this project's VMs first touching
// fresh memory costs more than reading it, see core/large_page_allocator.hpp).
#include <cstddef>
#include <span>
#include <string>

namespace ibl {

class MappedFile {
 public:
  // ToolError(path, "<problem>: cannot open/map (reason)"); an empty file maps to no bytes.
  MappedFile(const std::string& path, const std::string& problem);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::span<const char> bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ibl
