#include "core/address_space.hpp"

#include <sys/mman.h>
#include <sys/resource.h>

namespace ibl {

bool addressSpaceAvailable(std::size_t bytes) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return true;
  // Reserved, never touched: costs no memory, only the address range, given back at once.
  void* p = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) return false;
  ::munmap(p, bytes);
  return true;
}

std::string addressSpaceShortage(const std::string& what, std::size_t bytes) {
  return "out of memory: " + what + " needs " + std::to_string((bytes + (1 << 20) - 1) >> 20) +
         " MB of address space, more than this process's limit leaves (ulimit -v)";
}

std::size_t threadStackBytes() {
  rlimit limit{};
  constexpr std::size_t kUnlimitedDefault = std::size_t(2) << 20;  // glibc's stack for RLIMIT_STACK unlimited
  if (::getrlimit(RLIMIT_STACK, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return kUnlimitedDefault;
  return static_cast<std::size_t>(limit.rlim_cur);
}

}  // namespace ibl
