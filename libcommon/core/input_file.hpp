#pragma once
// Every file a tool reads is opened here once: a fifo would block open() and
// /dev/zero would feed a format probe for ever, so anything but a regular file
// is refused by name before a byte is read, and the error says why the file
// cannot be read (not a misleading "wrong magic" for a file one may not open).
// Each one is also recorded as an input of the process (core/output_guard), so
// no output of the same command can replace it.
#include <cstdint>
#include <filesystem>
#include <string>

namespace ibl {

class InputFile {
 public:
  // ToolError naming the file: "no such file", "is a folder, not the <what>",
  // "is a fifo (named pipe), not a regular file", "cannot open the <what>: <errno text>".
  InputFile(const std::filesystem::path& path, const std::string& what);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  int fd() const { return fd_; }
  std::uint64_t size() const { return size_; }
  // Reads up to n bytes at offset; returns how many (fewer only at the end of the file).
  std::size_t readAt(void* buffer, std::size_t n, std::uint64_t offset) const;

 private:
  std::string name_, what_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// The same checks without keeping the file open (a reader that opens it by name itself, as OpenImageIO does).
std::uint64_t checkInputFile(const std::filesystem::path& path, const std::string& what);

}  // namespace ibl
