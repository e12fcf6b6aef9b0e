#include "core/file_bytes.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace ibl {

FileBytes::FileBytes(const std::string& path, const std::string& what) {
  const InputFile file(path, what);
  size_ = static_cast<std::size_t>(file.size());
  data_ = std::make_unique_for_overwrite<char[]>(size_);
  if (file.readAt(data_.get(), size_, 0) != size_) throw ToolError(path, "cannot read the " + what + ": it shrank");
}

}  // namespace ibl
