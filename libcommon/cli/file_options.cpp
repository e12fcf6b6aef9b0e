#include "cli/file_options.hpp"

#include <vector>

#include "core/output_guard.hpp"

namespace ibl {

namespace {

struct FileOptions {
  std::vector<const CLI::Option*> inputs, outputs;
};

FileOptions& fileOptions() {
  static FileOptions f;
  return f;
}

}  // namespace

CLI::Option* inputFile(CLI::Option* option) {
  fileOptions().inputs.push_back(option);
  return option;
}

CLI::Option* outputFile(CLI::Option* option) {
  fileOptions().outputs.push_back(option);
  return option;
}

void checkFileOptions() {
  for (const CLI::Option* option : fileOptions().inputs)
    for (const std::string& path : option->results())
      if (!path.empty()) noteInput(path);
  for (const CLI::Option* option : fileOptions().outputs)
    for (const std::string& path : option->results())
      if (!path.empty()) declareOutput(path, option->get_name());
}

}  // namespace ibl
