#pragma once
// A file written with every write, seek and the close checked: a full disk
// (ENOSPC) or a file-size limit (EFBIG) must fail the output before it is
// renamed into place. The first error sticks, because some writers (OpenEXR's
// OutputFile destructor) swallow exceptions: finish() reports it afterwards.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ibl {

class CheckedFile {
 public:
  // Creates or truncates path; name and what are for messages: "<name>: cannot write <what>: <reason>".
  CheckedFile(const std::filesystem::path& path, std::string name, std::string what);
  ~CheckedFile();  // closes without reporting: call finish()
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  void write(const void* data, std::size_t n);  // ToolError on failure (and remembered)
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  void seek(std::uint64_t offset);
  std::uint64_t tell() const { return position_; }
  // Closes the file; ToolError for the first error of any write or seek, or of the close.
  void finish();

 private:
  [[noreturn]] void fail(int error);
  std::string name_, what_;
  int fd_ = -1;
  int error_ = 0;
  std::uint64_t position_ = 0;
};

}  // namespace ibl
