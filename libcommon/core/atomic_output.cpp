#include "core/atomic_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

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

void writeFileAtomically(const fs::path& target, std::initializer_list<std::string_view> parts,
                         const std::string& what) {
  AtomicOutput out(target);
  const auto fail = [&](int error) {
    throw ToolError(target.string(), "cannot write " + what + ": " + std::strerror(error));
  };
  const int fd = ::open(out.tempPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(errno);
  for (std::string_view part : parts) {
    while (!part.empty()) {
      const ssize_t n = ::write(fd, part.data(), part.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int error = errno;
        ::close(fd);
        fail(error);
      }
      part.remove_prefix(static_cast<std::size_t>(n));
    }
  }
  if (::close(fd) != 0) fail(errno);
  out.commit();
}

}  // namespace ibl
