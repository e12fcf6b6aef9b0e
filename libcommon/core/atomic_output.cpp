#include "core/atomic_output.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>

#include "core/error.hpp"

namespace ibl {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  static std::atomic<unsigned> counter{0};
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir)) throw ToolError(target_.string(), "output folder does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw ToolError(target_.string(), "output folder is not writable");
  const std::string name = "." + target_.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                           std::to_string(counter++) + target_.extension().string();
  temp_ = dir / name;
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw ToolError(target_.string(), "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

}  // namespace ibl
