#include "core/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace ibl {

MappedFile::MappedFile(const std::string& path, const std::string& problem) {
  std::optional<InputFile> file;
  try {
    file.emplace(path, "file");
  } catch (const ToolError& e) {
    throw ToolError(path, problem + ": " + e.what());
  }
  size_ = static_cast<std::size_t>(file->size());
  if (size_ > 0) {
    // MAP_POPULATE: the page-cache pages are mapped in one go instead of one fault per 4 KB.
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file->fd(), 0);
    if (p == MAP_FAILED) throw ToolError(path, problem + ": cannot map (" + std::strerror(errno) + ")");
    data_ = static_cast<const char*>(p);
  }
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace ibl
