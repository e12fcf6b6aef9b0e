#include "core/file_bytes.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace ibl {

void refuseFolder(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ToolError(path, "is a folder, not the " + what);
}

FileBytes::FileBytes(const std::string& path, const std::string& what) {
  refuseFolder(path, what);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ToolError(path, "cannot open the " + what);
  const std::streamoff end = in.tellg();
  if (end < 0) throw ToolError(path, "cannot read the " + what);
  size_ = static_cast<std::size_t>(end);
  data_ = std::make_unique_for_overwrite<char[]>(size_);
  in.seekg(0);
  in.read(data_.get(), static_cast<std::streamsize>(size_));
  if (!in) throw ToolError(path, "cannot read the " + what);
}

}  // namespace ibl
