#include "cli/tool_main.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/file_options.hpp"
#include "cli/number_checks.hpp"
#include "core/error.hpp"
#include "core/output_guard.hpp"

namespace ibl {

void configureApp(CLI::App& app, const std::string& toolName) {
  app.name(toolName);
  app.set_version_flag("--version", toolName + " (brdf-ibl) " BRDFIBL_VERSION);
  app.get_formatter()->column_width(34);
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which every writer
  // reports and cleans up after, instead of killing the process with its temporary left.
  std::signal(SIGXFSZ, SIG_IGN);
  guardOutputs(true);  // no output of a tool may replace one of its inputs (core/output_guard)
}

namespace {

// The arguments no option or positional took, of the deepest subcommand given.
std::vector<std::string> leftOver(const CLI::App& app) {
  std::vector<std::string> extra;
  for (const CLI::App* sub = &app; sub;) {
    for (const std::string& arg : sub->remaining()) extra.push_back(arg);
    const auto parsed = sub->get_subcommands();
    sub = parsed.empty() ? nullptr : parsed.front();
  }
  return extra;
}

std::string subcommandNames(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + sub->get_name();
  return names;
}

// "Could not convert: --count = 1e3" -> "--count: cannot read 1e3 as its value".
std::string conversionMessage(const std::string& what) {
  const std::string head = "Could not convert: ";
  const auto eq = what.find(" = ");
  if (what.rfind(head, 0) != 0 || eq == std::string::npos) return what;
  return what.substr(head.size(), eq - head.size()) + ": cannot read " + what.substr(eq + 3) + " as its value";
}

// What CLI11 reports first is not always what is wrong, nor said plainly: with an
// unknown option among the arguments it says "input is required" or "The following
// arguments were not expected: 8 --face-size"; a mistyped subcommand is "A subcommand
// is required"; an option given twice "At Most 1 required but received 2".
std::string usageMessage(const CLI::App& app, const CLI::ParseError& e) {
  const bool required = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
  if (required || dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::vector<std::string> extra = leftOver(app);
    // No subcommand taken: the first word was meant as one (its options are strangers then).
    if (required && !extra.empty() && extra.front()[0] != '-' && app.get_subcommands().empty() &&
        !subcommandNames(app).empty())
      return "unknown subcommand " + extra.front() + " (give one of " + subcommandNames(app) + ")";
    for (const std::string& arg : extra)
      if (arg.size() > 1 && arg[0] == '-') return "unknown option " + arg;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string what = e.what();
    const auto at = what.find(": At Most 1 required");
    if (at != std::string::npos) return what.substr(0, at) + " is given more than once; give it once";
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e)) return conversionMessage(e.what());
  return e.what();
}

}  // namespace

std::string outOfMemoryMessage() {
  return "out of memory (a smaller input or size, or more memory for this process)";
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  checkEveryNumber(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    reportError(app.get_name(), "", usageMessage(app, e) + " (see --help)");
    return kExitUsage;
  }
  try {
    checkFileOptions();
  } catch (const ToolError& e) {
    reportError(app.get_name(), e.file(), e.what());
    return e.exitCode();
  }
  return std::nullopt;
}

void flushStandardOutput() {
  // Buffered output to a full disk or a closed pipe fails only here, when flushed.
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (failed) throw ToolError("standard output", std::string("cannot write: ") + std::strerror(errno ? errno : EIO));
}

int runGuarded(const std::string& toolName, const std::function<int()>& body) {
  try {
    const int code = body();
    flushStandardOutput();
    return code;
  } catch (const ToolError& e) {
    reportError(toolName, e.file(), e.what());
    return e.exitCode();
  } catch (const std::bad_alloc&) {
    reportError(toolName, lastInputName(), outOfMemoryMessage());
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
