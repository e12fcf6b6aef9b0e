#pragma once
// A whole file in memory, read at once into an uninitialised buffer of its size
// (zero-filling or growing a string of a 35 MB table costs more than parsing it).
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace ibl {

class FileBytes {
 public:
  // ToolError naming the file (core/input_file: not a regular file, cannot open, cannot read).
  FileBytes(const std::string& path, const std::string& what);
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

}  // namespace ibl
