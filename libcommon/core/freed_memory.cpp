#include "core/freed_memory.hpp"

#include <malloc.h>

namespace ibl {

void keepFreedMemory() {
  // Fixed values also switch off glibc's dynamic threshold; 32 MB is its largest mmap threshold.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace ibl
