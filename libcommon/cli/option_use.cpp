#include "cli/option_use.hpp"

#include "core/error.hpp"

namespace ibl {

void refuseUnlessUsed(const CLI::App& app, bool used, std::initializer_list<const char*> options,
                      const std::string& why) {
  if (used) return;
  for (const char* option : options)
    if (app.count(option) > 0) throw ToolError("", std::string(option) + " " + why, kExitUsage);
}

}  // namespace ibl
