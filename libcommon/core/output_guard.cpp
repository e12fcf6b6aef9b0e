#include "core/output_guard.hpp"

#include <sys/stat.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <vector>

#include "core/error.hpp"

namespace ibl {

namespace fs = std::filesystem;

namespace {

struct KnownFile {
  std::string name;   // as given, for messages
  fs::path resolved;  // symlinks and '..' resolved as far as the path exists
  std::optional<std::pair<std::uint64_t, std::uint64_t>> identity;  // device, inode
  std::string owner;                                                // outputs: who writes it
};

struct Registry {
  std::atomic<bool> on{false};
  std::mutex mutex;
  std::vector<KnownFile> inputs, outputs;
};

Registry& registry() {
  static Registry r;
  return r;
}

KnownFile describe(const fs::path& path) {
  KnownFile f;
  f.name = path.string();
  std::error_code ec;
  f.resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) f.resolved = fs::absolute(path, ec).lexically_normal();
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0)
    f.identity = std::pair{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
  return f;
}

bool same(const KnownFile& a, const KnownFile& b) {
  if (a.identity && b.identity) return *a.identity == *b.identity;
  return a.resolved == b.resolved;
}

void add(std::vector<KnownFile>& list, KnownFile f) {
  for (const KnownFile& k : list)
    if (same(k, f)) return;
  list.push_back(std::move(f));
}

void refuse(const Registry& r, const KnownFile& out) {
  for (const KnownFile& in : r.inputs)
    if (same(in, out))
      throw ToolError(out.name,
                      "is also an input of this command" + (in.name == out.name ? "" : " (" + in.name + ")") +
                          "; refusing to overwrite it: write the output elsewhere",
                      kExitUsage);
}

}  // namespace

void guardOutputs(bool on) {
  registry().on = on;
}

void noteInput(const fs::path& path) {
  Registry& r = registry();
  if (!r.on) return;
  KnownFile f = describe(path);
  const std::lock_guard lock(r.mutex);
  add(r.inputs, std::move(f));
}

void noteInput(const fs::path& path, std::uint64_t device, std::uint64_t inode) {
  Registry& r = registry();
  if (!r.on) return;
  KnownFile f = describe(path);
  f.identity = std::pair{device, inode};
  const std::lock_guard lock(r.mutex);
  add(r.inputs, std::move(f));
}

void refuseOverwritingInput(const fs::path& output) {
  Registry& r = registry();
  if (!r.on) return;
  const KnownFile out = describe(output);
  const std::lock_guard lock(r.mutex);
  refuse(r, out);
}

void declareOutput(const fs::path& output, const std::string& owner) {
  Registry& r = registry();
  if (!r.on) return;
  KnownFile out = describe(output);
  out.owner = owner;
  const std::lock_guard lock(r.mutex);
  refuse(r, out);
  for (const KnownFile& earlier : r.outputs)
    if (same(earlier, out))
      throw ToolError(out.name,
                      "would be written twice by this command (for " + earlier.owner + " and for " + owner +
                          "); give each output its own name",
                      kExitUsage);
  r.outputs.push_back(std::move(out));
}

std::string lastInputName() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  return r.inputs.empty() ? std::string() : r.inputs.back().name;
}

void forgetInputsAndOutputs() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.inputs.clear();
  r.outputs.clear();
}

}  // namespace ibl
