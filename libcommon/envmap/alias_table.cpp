#include "envmap/alias_table.hpp"

#include <cmath>
#include <numeric>

namespace ibl {

namespace {

constexpr double kTwo32 = 4294967296.0;

// T = floor(q * 2^64) for q in [0, 1); q has 53 bits, so two exact steps.
void setThreshold(AliasCell& cell, double q) {
  const double hi = std::floor(q * kTwo32);
  const double lo = std::floor((q * kTwo32 - hi) * kTwo32);
  cell.thresholdHi = static_cast<std::uint32_t>(hi);
  cell.thresholdLo = static_cast<std::uint32_t>(lo);
}

std::uint64_t threshold(const AliasCell& c) {
  return (std::uint64_t(c.thresholdHi) << 32) | c.thresholdLo;
}

}  // namespace

std::vector<AliasCell> buildAliasTable(const std::vector<double>& weights) {
  const std::size_t n = weights.size();
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<double> q(n);
  std::vector<std::uint32_t> small, large;
  small.reserve(n);
  large.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    q[k] = weights[k] * (static_cast<double>(n) / total);
    (q[k] < 1.0 ? small : large).push_back(static_cast<std::uint32_t>(k));
  }
  std::vector<AliasCell> table(n);
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back(), l = large.back();
    small.pop_back();
    table[s].alias = l;
    setThreshold(table[s], q[s]);
    q[l] -= 1.0 - q[s];  // l gives the rest of s's cell
    if (q[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left holds q = 1 up to rounding: the cell keeps itself always.
  for (auto* rest : {&small, &large})
    for (std::uint32_t k : *rest) {
      table[k].alias = k;
      table[k].thresholdHi = table[k].thresholdLo = 0xFFFFFFFFu;
    }
  const std::vector<double> p = aliasProbabilities(table);
  for (std::size_t k = 0; k < n; ++k) table[k].probability = static_cast<float>(p[k]);
  return table;
}

std::vector<double> aliasProbabilities(const std::vector<AliasCell>& table) {
  // Sums of 2^-64 units, exact in 128 bits: cell k keeps T_k and gives 2^64 - T_k
  // to its alias (a cell aliased to itself keeps everything).
  using u128 = unsigned __int128;
  const std::size_t n = table.size();
  std::vector<u128> units(n, 0);
  const u128 one = u128(1) << 64;
  for (std::size_t k = 0; k < n; ++k) {
    const AliasCell& c = table[k];
    if (c.alias == k) {
      units[k] += one;
      continue;
    }
    const u128 t = threshold(c);
    units[k] += t;
    units[c.alias] += one - t;
  }
  std::vector<double> p(n);
  const double scale = std::ldexp(1.0, -64) / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<double>(units[k]) * scale;
  return p;
}

std::uint32_t aliasIndex(std::uint32_t hi, std::uint32_t lo, std::uint32_t n) {
  using u128 = unsigned __int128;
  const u128 r = (u128(hi) << 32) | lo;
  return static_cast<std::uint32_t>((r * n) >> 64);
}

std::uint32_t aliasSelect(const std::vector<AliasCell>& table, std::uint32_t index, std::uint32_t coinHi,
                          std::uint32_t coinLo) {
  const AliasCell& c = table[index];
  const std::uint64_t coin = (std::uint64_t(coinHi) << 32) | coinLo;
  return coin < threshold(c) ? index : c.alias;
}

}  // namespace ibl
