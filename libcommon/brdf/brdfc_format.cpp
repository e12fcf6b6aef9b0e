#include "brdf/brdfc_format.hpp"

#include <cstring>
#include <filesystem>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/file_bytes.hpp"

namespace ibl::brdf {

namespace {

class Writer {
 public:
  template <class T>
  void pod(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the build targets little-endian machines only
    out.append(b, sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    out += s;
  }
  std::string out;
};

// Reads with bounds checks: a truncated or corrupt payload is an error, never a crash.
class Reader {
 public:
  Reader(const std::string& data, std::string file) : data_(data), file_(std::move(file)) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint32_t>();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::uint32_t count(std::uint32_t itemMinBytes) {
    const auto n = pod<std::uint32_t>();
    if (static_cast<std::uint64_t>(n) * itemMinBytes > data_.size() - pos_) corrupt();
    return n;
  }
  bool atEnd() const { return pos_ == data_.size(); }
  [[noreturn]] void corrupt() const {
    throw ToolError(file_, "corrupt compiled BRDF (inconsistent contents); rebuild it with brdf-compile");
  }

 private:
  void need(std::size_t n) const {
    if (n > data_.size() - pos_) corrupt();
  }
  const std::string& data_;
  std::string file_;
  std::size_t pos_ = 0;
};

std::string payload(const CompiledBrdf& b) {
  Writer w;
  w.str(b.sourcePath);
  w.str(b.displayName);
  w.pod(b.sourceHash);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(b.shaderHashes.size()));
  for (const auto& [f, h] : b.shaderHashes) w.str(f), w.pod(h);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(b.overrides.size()));
  for (const auto& o : b.overrides) w.str(o);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(b.parameters.size()));
  for (const Parameter& p : b.parameters) {
    w.pod<std::uint8_t>(static_cast<std::uint8_t>(p.type));
    w.str(p.name);
    w.pod<std::int32_t>(p.line);
    w.pod(p.min), w.pod(p.max);
    for (float v : p.defaults) w.pod(v);
    for (float v : p.value) w.pod(v);
  }
  for (int line : {b.provided.brdfLine, b.provided.sampleLine, b.provided.pdfLine, b.provided.piLine})
    w.pod<std::int32_t>(line);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(b.library.size()));
  for (const gl::SourceChunk& c : b.library) w.str(c.displayName), w.pod<std::int32_t>(c.firstLine), w.str(c.text);
  w.pod<std::uint32_t>(static_cast<std::uint32_t>(b.modes.size()));
  for (const auto& m : b.modes) w.str(m);
  return w.out;
}

CompiledBrdf parsePayload(const std::string& data, const std::string& file) {
  Reader r(data, file);
  CompiledBrdf b;
  b.sourcePath = r.str();
  b.displayName = r.str();
  b.sourceHash = r.pod<std::uint64_t>();
  for (auto n = r.count(12); n-- > 0;) {
    std::string f = r.str();
    b.shaderHashes.emplace_back(std::move(f), r.pod<std::uint64_t>());
  }
  for (auto n = r.count(4); n-- > 0;) b.overrides.push_back(r.str());
  // The smallest parameter: u8 type, an empty name (u32), i32 line, f32 min, max, default[3], value[3].
  for (auto n = r.count(41); n-- > 0;) {
    Parameter p;
    const auto type = r.pod<std::uint8_t>();
    if (type > 2) r.corrupt();
    p.type = static_cast<ParamType>(type);
    p.name = r.str();
    p.line = r.pod<std::int32_t>();
    p.min = r.pod<float>(), p.max = r.pod<float>();
    for (float& v : p.defaults) v = r.pod<float>();
    for (float& v : p.value) v = r.pod<float>();
    b.parameters.push_back(std::move(p));
  }
  b.provided.brdfLine = r.pod<std::int32_t>();
  b.provided.sampleLine = r.pod<std::int32_t>();
  b.provided.pdfLine = r.pod<std::int32_t>();
  b.provided.piLine = r.pod<std::int32_t>();
  for (auto n = r.count(12); n-- > 0;) {
    gl::SourceChunk c;
    c.displayName = r.str();
    c.firstLine = r.pod<std::int32_t>();
    c.text = r.str();
    b.library.push_back(std::move(c));
  }
  for (auto n = r.count(4); n-- > 0;) b.modes.push_back(r.str());
  if (!r.atEnd()) r.corrupt();
  return b;
}

std::string quoteArg(const std::string& s) {
  if (s.find_first_of(" \t'\"$\\") == std::string::npos && !s.empty()) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string rebuildCommand(const std::string& cachePath, const CompiledBrdf& brdf) {
  std::string cmd = "brdf-compile " + quoteArg(brdf.sourcePath) + " -o " + quoteArg(cachePath);
  for (const auto& o : brdf.overrides) cmd += " --param " + quoteArg(o);
  return cmd;
}

std::string brdfcBytes(const CompiledBrdf& brdf) {
  const std::string body = payload(brdf);
  Writer w;
  w.out.append(kBrdfcMagic, sizeof(kBrdfcMagic));
  w.pod(kBrdfcVersion);
  w.pod<std::uint64_t>(body.size());
  w.out += body;
  w.pod(hashBytes(body));
  return w.out;
}

void writeBrdfc(const std::string& path, const CompiledBrdf& brdf) {
  writeFileAtomically(path, {brdfcBytes(brdf)}, "the compiled BRDF");
}

CompiledBrdf parseBrdfc(std::string_view data, const std::string& path) {
  const std::string rebuild = "rebuild it with brdf-compile FILE.brdf -o " + path;
  if (data.size() < 12 || std::memcmp(data.data(), kBrdfcMagic, sizeof(kBrdfcMagic)) != 0)
    throw ToolError(path, "not a compiled BRDF (wrong magic); " + rebuild);
  std::uint32_t version = 0;
  std::memcpy(&version, data.data() + 8, 4);
  if (version != kBrdfcVersion)
    throw ToolError(path, "compiled BRDF format version " + std::to_string(version) + ", this build reads version " +
                              std::to_string(kBrdfcVersion) + "; " + rebuild);
  std::uint64_t size = 0, sum = 0;
  if (data.size() < 20) throw ToolError(path, "truncated compiled BRDF; " + rebuild);
  std::memcpy(&size, data.data() + 12, 8);
  if (size > data.size() || data.size() - 20 < size || data.size() - 20 - size != 8)
    throw ToolError(path, "truncated or padded compiled BRDF (size does not match its header); " + rebuild);
  const std::string body(data.substr(20, size));
  std::memcpy(&sum, data.data() + 20 + size, 8);
  if (sum != hashBytes(body)) throw ToolError(path, "corrupt compiled BRDF (checksum mismatch); " + rebuild);
  return parsePayload(body, path);
}

void checkBrdfcFresh(const CompiledBrdf& b, const std::string& path) {
  const std::string again = "; rebuild it with " + rebuildCommand(path, b);
  std::string bytes;
  try {
    bytes = readBrdfBytes(b.sourcePath);
  } catch (const ToolError&) {
    throw ToolError(path, "stale: its source " + b.sourcePath + " cannot be read" + again);
  }
  if (hashBytes(bytes) != b.sourceHash)
    throw ToolError(path, "stale: " + b.sourcePath + " changed since it was compiled" + again);
  for (const auto& [file, hash] : b.shaderHashes) {
    std::uint64_t now = 0;
    try {
      now = hashShaderFile(file);
    } catch (const ToolError&) {
      throw ToolError(path, "stale: shader file " + file + " it was built from is missing" + again);
    }
    if (now != hash) throw ToolError(path, "stale: shader file " + file + " changed since it was compiled" + again);
  }
}

CompiledBrdf readBrdfc(const std::string& path) {
  const FileBytes bytes(path, "compiled BRDF");
  CompiledBrdf b = parseBrdfc(bytes.view(), path);
  checkBrdfcFresh(b, path);
  return b;
}

}  // namespace ibl::brdf
