#include "envmap/alias_cells.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace ibl {

AliasCells::AliasCells(const PopulatedArray<AliasCell>& cells)
    : mapping_(cells.memory()), data_(cells.data()), size_(cells.size()) {}

AliasCells AliasCells::mapFile(const std::filesystem::path& path, std::size_t offset, std::size_t count) {
  AliasCells cells;
  if (count == 0) return cells;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ToolError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  const std::size_t bytes = offset + count * sizeof(AliasCell);
  // MAP_POPULATE: map the whole (page-cached) file now rather than fault it in page by page.
  void* p = ::mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  const int mapErrno = errno;
  ::close(fd);
  if (p == MAP_FAILED) throw ToolError(path.string(), std::string("cannot map: ") + std::strerror(mapErrno));
  cells.mapping_ = std::shared_ptr<const void>(p, [bytes](const void* q) { ::munmap(const_cast<void*>(q), bytes); });
  cells.data_ = reinterpret_cast<const AliasCell*>(static_cast<const char*>(p) + offset);
  cells.size_ = count;
  return cells;
}

}  // namespace ibl
