#include "core/limits.hpp"

#include <atomic>

#include "core/error.hpp"

namespace ibl::limits {

namespace {
std::atomic<bool> huge{false};
}

void allowHuge(bool allowed) {
  huge = allowed;
}

bool hugeAllowed() {
  return huge;
}

void check(const Limit& limit, std::uint64_t value, const std::string& what, const std::string& file) {
  if (value <= limit.maximum || huge) return;
  throw ToolError(
      file,
      what + " is above the " + describe(limit) + " (" + limit.reason + "); pass " + kOverrideFlag + " if you mean it",
      kExitUsage);
}

std::string describe(const Limit& limit) {
  return std::string(limit.quantity) + " limit " + std::to_string(limit.maximum);
}

}  // namespace ibl::limits
