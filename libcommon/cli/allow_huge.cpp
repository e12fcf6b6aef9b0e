#include "cli/allow_huge.hpp"

#include "core/limits.hpp"

namespace ibl {

void addAllowHugeFlag(CLI::App& app) {
  app.add_flag_callback(
      limits::kOverrideFlag, [] { limits::allowHuge(true); },
      "lift the size and count limits (docs/conventions.md, Limits); the driver's own limits still apply");
}

}  // namespace ibl
