#pragma once
// The .brdfc cache: a little-endian binary file (docs/brdf-format.md):
//   magic "BRDFC\r\n\x1a" (8 bytes), u32 version,
//   u64 payload size, payload, u64 FNV-1a of the payload.
// Payload: source path, display name, u64 source hash; shader files (path, u64 hash);
// overrides; parameters (u8 type, name, i32 line, f32 min, max, default[3], value[3]);
// provided lines (i32 BRDF, sampleBRDF, pdfBRDF, PI); library chunks (name, i32 line, text);
// mode files. Strings are u32 length + bytes; lists are u32 count + items.
#include <string>
#include <string_view>

#include "brdf/compiled_brdf.hpp"

namespace ibl::brdf {

inline constexpr char kBrdfcMagic[8] = {'B', 'R', 'D', 'F', 'C', '\r', '\n', '\x1a'};
inline constexpr std::uint32_t kBrdfcVersion = 1;

// Writes atomically (temporary name, then rename).
void writeBrdfc(const std::string& path, const CompiledBrdf& brdf);

// The file's bytes (what writeBrdfc writes).
std::string brdfcBytes(const CompiledBrdf& brdf);

// Parses a .brdfc's bytes (path names it in messages): wrong magic, another version,
// truncation or corruption are ToolErrors saying how to rebuild. Reads no other file.
CompiledBrdf parseBrdfc(std::string_view bytes, const std::string& path);
// Refuses a compiled BRDF whose source or shader files changed since (they are read).
void checkBrdfcFresh(const CompiledBrdf& brdf, const std::string& path);

// parseBrdfc, then checkBrdfcFresh: wrong magic, another version, truncation or corruption, and a
// source or shader file that changed since are ToolErrors saying how to rebuild.
CompiledBrdf readBrdfc(const std::string& path);

// The command that rebuilds a cache, for error messages.
std::string rebuildCommand(const std::string& cachePath, const CompiledBrdf& brdf);

}  // namespace ibl::brdf
