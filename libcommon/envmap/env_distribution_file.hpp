#pragma once
// The .envcdf cache file (docs/envcdf.md), little-endian:
//
//   0  char[8] magic "IBLENVCD"      40 f64 totalPower
//   8  u32 format version (3)        48 f64 sampledPower
//  12  u32 header bytes (table start) 56 f64 compensationMean
//  16  u64 source hash (cubeHash)    64 u64 cell count (6 F^2, or 0 for the uniform fallback)
//  24  u32 face size                 72 u32 source name bytes, 76 u32 build option bytes
//  28  u32 source channels           80 u64 checksum (core/checksum): XXH3-64 of bytes 0..79 and
//  32  u32 weighting (0 luminance, 1 average, 2 max)      88..table, then of the table's block digests
//  36  u32 flags (1: MIS-compensated) 88 source name, build options, zero padding to 16 bytes
//  then per cell, in texel order: u32 alias, u32 threshold hi, u32 threshold lo, f32 probability
//  (the RGBA32UI texel the shader reads). The file is exactly header + 16 * cells bytes.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "envmap/cube.hpp"
#include "envmap/env_distribution.hpp"

namespace ibl {

inline constexpr char kEnvCdfMagic[8] = {'I', 'B', 'L', 'E', 'N', 'V', 'C', 'D'};
// 2: the source hash is per face row (cubeHash); 3: the whole-file checksum.
inline constexpr std::uint32_t kEnvCdfVersion = 3;

// Atomic (temporary name, then rename).
void writeEnvDistribution(const std::filesystem::path& path, const EnvDistribution& dist);

// Throws ToolError naming the file for a wrong magic, another version, a
// truncated or overlong file, a checksum that does not match (a changed bit
// anywhere), or inconsistent contents; each message says how to rebuild it
// (never over the map it was built from).
EnvDistribution readEnvDistribution(const std::filesystem::path& path);
// The same checks on a whole file's bytes already in memory (name is for messages); the table is copied.
EnvDistribution parseEnvDistribution(std::span<const char> bytes, const std::string& name);

// Refuses a distribution built from another map than `cube` (its hash and face size).
void checkDistributionMatches(const EnvDistributionInfo& info, const std::filesystem::path& path, const CubeMap& cube,
                              const std::string& mapName);

// Which render modes use an environment distribution at all (env-is, mis); the
// others (uniform, brdf-is, convolution, directional) never build or read one.
bool modeUsesEnvDistribution(const std::string& mode);
// Refuses a distribution a mode may not use: a MIS-compensated one for anything but mis.
void checkDistributionForMode(const EnvDistributionInfo& info, const std::filesystem::path& path,
                              const std::string& mode);

// What the renderer calls for env-is and mis: reads the file and refuses it when it was built
// from another map than `cube` (named mapName in messages) or may not serve `mode`.
EnvDistribution loadEnvDistributionFor(const std::filesystem::path& path, const CubeMap& cube,
                                       const std::string& mapName, const std::string& mode);

// `envcdf build SOURCE -o FILE [options]`, the command that rebuilds it.
std::string rebuildCommand(const EnvDistributionInfo& info, const std::filesystem::path& path);

}  // namespace ibl
