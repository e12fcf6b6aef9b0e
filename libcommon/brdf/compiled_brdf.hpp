#pragma once
// A BRDF ready for the GPU: its parameters (with --param overrides applied),
// which functions it provides, and the assembled library sources. Built from a
// .brdf file, or read back from the .brdfc cache that brdf-compile writes.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "brdf/assembly.hpp"
#include "brdf/brdf_file.hpp"
#include "brdf/brdf_textures.hpp"
#include "core/hash.hpp"

namespace ibl::brdf {

struct CompiledBrdf {
  std::string sourcePath;   // the .brdf file, absolute
  std::string displayName;  // what shader messages call it (the path as given)
  std::uint64_t sourceHash = 0;
  std::vector<std::pair<std::string, std::uint64_t>> shaderHashes;  // shaders/ files used -> hash
  std::vector<std::string> overrides;                               // the --param arguments, for rebuilding
  std::vector<Parameter> parameters;
  Provided provided;
  std::vector<gl::SourceChunk> library;
  std::vector<std::string> modes;  // render-mode main files it was compiled with
  TextureUploader uploadTextures;  // the BRDF's own textures (measured data); empty for analytic files
  bool measured = false;           // a table (docs/measured-brdfs.md): no .brdfc, no parameters
};

// FNV-1a, 64 bits (core/hash.hpp), of a string's bytes.
std::uint64_t hashBytes(const std::string& bytes, std::uint64_t seed = kFnvOffset64);
// Hash of a shader file under shaders/ with its includes expanded.
std::uint64_t hashShaderFile(const std::string& relative);

// Parses, applies overrides, analyses and assembles; no GL needed.
CompiledBrdf compileBrdfFile(const std::string& path, const std::vector<std::string>& overrides);

// A .brdfc (read and checked) or a .brdf (compiled now), chosen by extension.
// Measured data go through measured/brdf_argument.hpp, the tools' one entry.
CompiledBrdf loadBrdf(const std::string& path);

}  // namespace ibl::brdf
