#include "core/checked_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace ibl {

CheckedFile::CheckedFile(const std::filesystem::path& path, std::string name, std::string what)
    : name_(std::move(name)), what_(std::move(what)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail(errno);
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void CheckedFile::fail(int error) {
  if (error_ == 0) error_ = error;
  throw ToolError(name_, "cannot write " + what_ + ": " + std::strerror(error_));
}

void CheckedFile::write(const void* data, std::size_t n) {
  if (error_ != 0) fail(error_);
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t done = ::write(fd_, p, n);
    if (done < 0 && errno == EINTR) continue;
    if (done < 0) fail(errno);
    p += done;
    n -= static_cast<std::size_t>(done);
    position_ += static_cast<std::uint64_t>(done);
  }
}

void CheckedFile::seek(std::uint64_t offset) {
  if (error_ != 0) fail(error_);
  if (::lseek(fd_, static_cast<off_t>(offset), SEEK_SET) < 0) fail(errno);
  position_ = offset;
}

void CheckedFile::finish() {
  if (fd_ < 0 && error_ == 0) return;
  const int fd = fd_;
  fd_ = -1;
  const int closed = fd >= 0 ? ::close(fd) : 0;
  if (error_ != 0) fail(error_);
  if (closed != 0) fail(errno);
}

}  // namespace ibl
