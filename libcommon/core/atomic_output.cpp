#include "core/atomic_output.hpp"

#include <unistd.h>

#include <atomic>

#include "core/checked_file.hpp"
#include "core/error.hpp"
#include "core/output_guard.hpp"

namespace ibl {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  static std::atomic<unsigned> counter{0};
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir)) throw ToolError(target_.string(), "output folder does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw ToolError(target_.string(), "output folder is not writable");
  refuseOverwritingInput(target_);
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

void writeFileAtomically(const fs::path& target, std::initializer_list<std::string_view> parts,
                         const std::string& what) {
  AtomicOutput out(target);
  CheckedFile file(out.tempPath(), target.string(), what);
  for (std::string_view part : parts) file.write(part);
  file.finish();
  out.commit();
}

}  // namespace ibl
