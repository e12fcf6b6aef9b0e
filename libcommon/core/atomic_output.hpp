#pragma once
// Every output is written under a temporary name in the destination folder and
// renamed into place once complete (CONVENTIONS), so Make never sees a
// truncated file as up to date. The temporary keeps the extension, because
// image writers choose the format from it.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace ibl {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();  // removes the temporary unless commit() succeeded
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  void commit();  // rename onto the target; throws ToolError on failure

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Writes the parts, in order, as one file through an AtomicOutput. A failed
// write or close (a full disk: ENOSPC, a file-size limit: EFBIG) is a ToolError
// "cannot write <what>: <reason>" and leaves nothing behind.
void writeFileAtomically(const std::filesystem::path& target, std::initializer_list<std::string_view> parts,
                         const std::string& what);

}  // namespace ibl
