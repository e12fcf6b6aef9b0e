#include "brdf/compiled_brdf.hpp"

#include <filesystem>

#include "brdf/brdfc_format.hpp"

namespace ibl::brdf {

std::uint64_t hashBytes(const std::string& bytes, std::uint64_t seed) {
  return fnv1a64Bytes(bytes.data(), bytes.size(), seed);
}

std::uint64_t hashShaderFile(const std::string& relative) {
  std::uint64_t h = hashBytes("");
  const gl::ShaderSource source(relative);
  for (const gl::SourceChunk& c : source.chunks()) h = hashBytes(c.text, hashBytes(c.displayName, h));
  return h;
}

CompiledBrdf compileBrdfFile(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string bytes = readBrdfBytes(path);
  BrdfFile file = parseBrdfText(path, bytes);
  for (const std::string& o : overrides) applyOverride(file, o);
  CompiledBrdf out;
  out.sourcePath = std::filesystem::absolute(path).lexically_normal().string();
  out.displayName = path;
  out.sourceHash = hashBytes(bytes);
  out.overrides = overrides;
  out.provided = analyse(file);
  Library library = assembleLibrary(file, out.provided);
  for (const std::string& f : library.shaderFiles) out.shaderHashes.emplace_back(f, hashShaderFile(f));
  out.parameters = std::move(file.parameters);
  out.library = std::move(library.chunks);
  return out;
}

CompiledBrdf loadBrdf(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".brdfc") return readBrdfc(path);
  return compileBrdfFile(path, {});
}

}  // namespace ibl::brdf
