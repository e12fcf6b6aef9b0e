#include "core/file_bytes.hpp"

#include <fstream>

#include "core/error.hpp"

namespace ibl {

FileBytes::FileBytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ToolError(path, "cannot open the " + what);
  size_ = static_cast<std::size_t>(in.tellg());
  data_ = std::make_unique_for_overwrite<char[]>(size_);
  in.seekg(0);
  in.read(data_.get(), static_cast<std::streamsize>(size_));
  if (!in) throw ToolError(path, "cannot read the " + what);
}

}  // namespace ibl
