#pragma once
// Vose's alias method (Vose 1991, "A linear algorithm for generating random
// numbers with a given distribution") over any number of cells, built in exact
// integer arithmetic and stored with a 64-bit threshold per cell.
//
// Why an alias table: one 1D float CDF over a 2048-face cube (25M texels)
// cannot even address most texels with a 24-bit uniform, and next to a sun
// 1e8 times brighter the sky's CDF steps round to zero width. An alias table
// spends one uniform index draw (64-bit, so every cell is reachable) and one
// coin per sample, whatever the dynamic range: cell k is kept with
// probability T_k / 2^64 and otherwise gives way to alias_k.
//
// Why integers: Vose's method in doubles subtracts each donation from the big
// cell's remainder, and the rounding piles up there (a first version in
// doubles was off by ~1e-8 relative on a real HDRI; the error grows with the
// big cell's share, so with the sun). Here each weight becomes an integer
// share of n * 2^64 units (floor of the double product; the shares' sum is
// made exact in 128 bits by the largest cell) and every step is exact, so a
// texel's probability is its weight to within 2^-52 relative plus one unit
// (2^-64 / n): 1e-3 relative for every texel above ~3e-17 of the mean.
//
// Each cell's stored probability (for pdfs) is its share, which is exactly
// what the table samples; aliasProbabilities recomputes it from the stored
// integers alone, for tests.
#include <cstdint>
#include <span>
#include <vector>

#include "core/populated_array.hpp"
#include "envmap/alias_cells.hpp"

namespace ibl {

// weights: non-negative and finite with a positive sum, at most 2^32 - 3 of them
// (std::invalid_argument otherwise: callers check their input first).
AliasCells buildAliasTable(std::span<const float> weights);
// The same in place, without a separate weight array (for 25M cells that is 100 MB of fresh
// memory): on entry each cell's probability field holds its weight, the rest is zero. Parallel
// passes over fixed blocks, then the serial sweep; the result does not depend on `threads`
// (<= 0: every core).
void buildAliasTableInPlace(PopulatedArray<AliasCell>& cells, int threads);

// Every cell's share under the stored table, from its integers alone, exactly: in units of
// 2^-64 of a cell (so they sum to n * 2^64), the probability times n * 2^64.
using AliasUnits = unsigned __int128;
std::vector<AliasUnits> aliasShares(std::span<const AliasCell> table);
// The probability of every cell under the stored table (its share, in double).
std::vector<double> aliasProbabilities(std::span<const AliasCell> table);

// The cell a 64-bit index draw (hi, lo) and 64-bit coin (hi, lo) select:
// index = floor((hi * 2^32 + lo) * n / 2^64), exact (what the shader computes).
std::uint32_t aliasIndex(std::uint32_t hi, std::uint32_t lo, std::uint32_t n);
std::uint32_t aliasSelect(std::span<const AliasCell> table, std::uint32_t index, std::uint32_t coinHi,
                          std::uint32_t coinLo);

}  // namespace ibl
