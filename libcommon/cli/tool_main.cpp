#include "cli/tool_main.hpp"

#include <iostream>

#include "core/error.hpp"

namespace ibl {

void configureApp(CLI::App& app, const std::string& toolName) {
  app.name(toolName);
  app.set_version_flag("--version", toolName + " (brdf-ibl) " BRDFIBL_VERSION);
  app.get_formatter()->column_width(34);
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    reportError(app.get_name(), "", std::string(e.what()) + " (see --help)");
    return kExitUsage;
  }
  return std::nullopt;
}

int runGuarded(const std::string& toolName, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ToolError& e) {
    reportError(toolName, e.file(), e.what());
    return e.exitCode();
  } catch (const std::bad_alloc&) {
    reportError(toolName, "", "out of memory");
    return kExitError;
  } catch (const std::exception& e) {
    reportError(toolName, "", std::string("internal error: ") + e.what());
    return kExitError;
  }
}

void reportError(const std::string& toolName, const std::string& file, const std::string& message) {
  std::cerr << toolName << ": " << (file.empty() ? "" : file + ": ") << message << std::endl;
}

void reportNote(const std::string& toolName, const std::string& message) {
  std::cerr << toolName << ": " << message << std::endl;
}

}  // namespace ibl
