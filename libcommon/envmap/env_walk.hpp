#pragma once
// The environment table walked in a space-filling order (docs/samplers.md, "Environment
// lists"): the sobol sampler's environment lists draw their texel by inverting the
// cumulative sum of the alias table's own shares along a Hilbert curve over each face, faces
// in order, instead of through the alias table. A low-discrepancy 1D coordinate then keeps
// its stratification on the sphere: a 2^-k interval of it is a 2^-k share of the light in a
// compact patch of texels, where the alias table's index order (rows) and its alias jumps
// scatter it. Each texel's probability is exactly its alias-table share (the same integers),
// so the pdf of a sample is the table's, as pdfEnv computes it.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "envmap/alias_cell.hpp"

namespace ibl {

// The texel indices k = (face * F + j) * F + i in walk order: each face along a Hilbert curve
// over the next power of two (texels outside the face skipped), faces 0..5.
std::vector<std::uint32_t> envWalkOrder(int faceSize);

// Walk entry h: (prefix bits 95..64, 63..32, 31..0, texel index), the prefix the sum of the
// shares (alias_table.hpp's units of 2^-64 cell) of entries before h. A table of n cells sums
// to n * 2^64 < 2^96.
using EnvWalkEntry = std::array<std::uint32_t, 4>;
std::vector<EnvWalkEntry> buildEnvWalk(std::span<const AliasCell> table, int faceSize);

// The entry a 96-bit uniform v = (v[0] the top word, v[1], v[2]) selects: the one whose share
// interval holds t = floor(v * n / 2^32), n the cell count (so entry h is drawn with probability
// its share / (n 2^64), to within 2^-96), by binary search over the whole walk. envWalkTexel is
// its texel: the CPU twin of ibl_envWalkTexel (shaders/env/env_walk.glsl), the same integers.
std::uint32_t envWalkEntry(std::span<const EnvWalkEntry> walk, const std::array<std::uint32_t, 3>& v);
std::uint32_t envWalkTexel(std::span<const EnvWalkEntry> walk, const std::array<std::uint32_t, 3>& v);

// A guide table (Chen and Asau's cutpoints) that narrows the shader's search: guide[j] is the
// entry of the smallest v whose top guideBits bits are j, so a v with those bits lies in entries
// [guide[j], guide[j + 1]] (the last j: up to the end). 2^guideBits <= n, at most 2^16.
int envWalkGuideBits(std::size_t entries);
std::vector<std::uint32_t> buildEnvWalkGuide(std::span<const EnvWalkEntry> walk, int guideBits);

}  // namespace ibl
