#pragma once
// Whether this process may still map a given amount of memory. Some libraries
// cannot fail cleanly while they load: OpenImageIO pulls in log4cplus, whose
// start-up deadlocks when it cannot start its threads, so a tool under a tight
// `ulimit -v` hangs in dlopen. Asking first turns that into an error.
#include <cstddef>
#include <string>

namespace ibl {

// True when `bytes` of address space can be reserved now (always, without an address-space limit).
bool addressSpaceAvailable(std::size_t bytes);

// "out of memory: <what> needs N MB of address space, more than this process's limit leaves (ulimit -v)".
std::string addressSpaceShortage(const std::string& what, std::size_t bytes);

// The address space one more thread takes: its stack, as glibc sizes it from RLIMIT_STACK.
std::size_t threadStackBytes();

}  // namespace ibl
