#pragma once
// A whole file in memory, read at once into an uninitialised buffer of its size
// (zero-filling or growing a string of a 35 MB table costs more than parsing it).
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace ibl {

// ToolError "is a folder, not the <what>": a folder opens as a stream on Linux, and
// its "size" is no size at all, so every reader of a named input file checks first.
void refuseFolder(const std::string& path, const std::string& what);

class FileBytes {
 public:
  // ToolError naming the file ("cannot open the <what>" / "cannot read the <what>").
  FileBytes(const std::string& path, const std::string& what);
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

}  // namespace ibl
