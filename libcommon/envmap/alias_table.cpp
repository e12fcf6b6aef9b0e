#include "envmap/alias_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"

namespace ibl {

namespace {

using u128 = unsigned __int128;
constexpr u128 kCell = u128(1) << 64;  // one cell's capacity, in units of 2^-64 of a cell
constexpr double kTwo64 = 18446744073709551616.0, kInvTwo64 = 1.0 / kTwo64;

// u128 to double without the (slow) library conversion.
double toDouble(u128 v) {
  return static_cast<double>(static_cast<std::uint64_t>(v >> 64)) * kTwo64 +
         static_cast<double>(static_cast<std::uint64_t>(v));
}

std::uint64_t threshold(const AliasCell& c) {
  return (std::uint64_t(c.thresholdHi) << 32) | c.thresholdLo;
}

void setThreshold(AliasCell& cell, std::uint64_t t) {
  cell.thresholdHi = static_cast<std::uint32_t>(t >> 32);
  cell.thresholdLo = static_cast<std::uint32_t>(t);
}

// Markers in the alias field while building (real aliases are < n <= 2^32 - 3).
constexpr std::uint32_t kPending = 0xFFFFFFFFu;  // a former big cell, now under capacity, not yet placed
constexpr std::uint32_t kLarge = 0xFFFFFFFEu;    // a big cell not yet used

// Fixed blocks for the parallel passes, so sums (and the table) do not depend on the thread count.
constexpr std::size_t kBlock = std::size_t(1) << 16;

// Each weight as an integer share of n * 2^64 units, the shares summing to exactly
// that: the double rounding (<= 2^-53 relative per weight) goes to the largest cell.
// The weights are read from the cells' probability fields, where the caller put them;
// a cell's weight stays there until the cell is finished (see buildAliasTableInPlace).
class IntegerShares {
 public:
  IntegerShares(PopulatedArray<AliasCell>& cells, int threads) : c_(cells) {
    const std::size_t n = c_.size(), blocks = (n + kBlock - 1) / kBlock;
    std::vector<double> total(blocks, 0.0);
    std::vector<std::size_t> largest(blocks, 0);
    std::vector<char> bad(blocks, 0);
    parallelFor(blocks, threads, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t b = b0; b < b1; ++b) {
        const std::size_t end = std::min(n, (b + 1) * kBlock);
        double sum = 0;
        std::size_t big = b * kBlock;
        for (std::size_t k = b * kBlock; k < end; ++k) {
          const float v = c_[k].probability;
          bad[b] |= !(v >= 0.0f && std::isfinite(v));
          sum += v;
          if (v > c_[big].probability) big = k;
        }
        total[b] = sum, largest[b] = big;
      }
    });
    double sum = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
      if (bad[b]) throw std::invalid_argument("alias table: a weight is negative or not finite");
      sum += total[b];
      if (c_[largest[b]].probability > c_[largest_].probability) largest_ = largest[b];
    }
    if (!(sum > 0) || n > 0xFFFFFFFDull) throw std::invalid_argument("alias table: no weight, or too many cells");
    scale_ = static_cast<double>(n) / sum * std::ldexp(1.0, 64);
  }
  std::size_t largest() const { return largest_; }
  // After the others' shares are known (their sum, in 2^-64 units): the largest takes the rest.
  void setLargest(u128 othersSum) { largestShare_ = (u128(c_.size()) << 64) - othersSum; }
  // The share of cell k while its weight is still in its probability field.
  u128 operator()(std::size_t k) const { return k == largest_ ? largestShare_ : rounded(k); }

 private:
  // floor(w * scale), exact for the double product (< 2^90, 53 bits): at most one unit under.
  u128 rounded(std::size_t k) const {
    const double x = double(c_[k].probability) * scale_;
    if (x < kTwo64) return static_cast<std::uint64_t>(x);
    const double hi = std::floor(x * kInvTwo64);
    return (u128(static_cast<std::uint64_t>(hi)) << 64) | static_cast<std::uint64_t>(x - hi * kTwo64);
  }
  PopulatedArray<AliasCell>& c_;
  double scale_ = 0;
  std::size_t largest_ = 0;
  u128 largestShare_ = 0;
};

}  // namespace

void buildAliasTableInPlace(PopulatedArray<AliasCell>& table, int threads) {
  const std::size_t n = table.size();
  IntegerShares share(table, threads);
  const std::size_t largest = share.largest();
  // Each cell's probability is exactly its share, whatever the sweep does with it. In parallel, first:
  // every small cell's probability, and its share as its threshold; big cells are marked and keep
  // their weight until the sweep finishes them. The largest cell waits for the others' sum.
  const double unit = std::ldexp(1.0, -64) / static_cast<double>(n);
  auto setShare = [&](std::size_t k, u128 units) {
    AliasCell& c = table[k];
    if (units < kCell) {
      c.probability = static_cast<float>(toDouble(units) * unit);
      setThreshold(c, static_cast<std::uint64_t>(units));
    } else {
      c.alias = kLarge;
    }
  };
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<u128> blockSum(blocks, 0);
  parallelFor(blocks, threads, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      u128 sum = 0;
      for (std::size_t k = b * kBlock, end = std::min(n, (b + 1) * kBlock); k < end; ++k) {
        if (k == largest) continue;
        const u128 units = share(k);
        sum += units;
        setShare(k, units);
      }
      blockSum[b] = sum;
    }
  });
  u128 others = 0;
  for (u128 v : blockSum) others += v;
  share.setLargest(others);
  setShare(largest, share(largest));
  // A big cell's probability, written when the sweep is done with its share (its weight goes).
  auto finishBig = [&](std::size_t k) { table[k].probability = static_cast<float>(toDouble(share(k)) * unit); };

  // Vose's method in exact integer arithmetic, as one forward sweep (no work
  // lists): the next cell s under capacity keeps its units as its threshold and
  // takes the rest from the current big cell l. When l falls under capacity it
  // is a small cell too: placed at once if the sweep has passed it, else parked
  // (its remainder in its own threshold) until the sweep reaches it. Every step
  // is exact, so no rounding piles up in the big cells.
  auto nextSmall = [&](std::size_t k) {
    while (k < n && table[k].alias == kLarge) ++k;
    return k;
  };
  auto nextLarge = [&](std::size_t k) {
    while (k < n && table[k].alias != kLarge) ++k;
    return k;
  };
  auto place = [&](std::size_t k, std::size_t alias, u128 units) {
    table[k].alias = static_cast<std::uint32_t>(alias);
    setThreshold(table[k], static_cast<std::uint64_t>(units));
  };
  std::size_t s = nextSmall(0), l = nextLarge(0);
  u128 rem = l < n ? share(l) : 0;
  while (s < n && l < n) {
    const std::size_t cur = s;
    const u128 units = threshold(table[cur]);  // a small cell's share, or a parked remainder
    place(cur, l, units);
    rem -= kCell - units;
    s = nextSmall(cur + 1);
    while (rem < kCell) {  // l is under capacity now
      const std::size_t done = l;
      finishBig(done);
      l = nextLarge(l + 1);
      if (done > cur) {  // not swept yet: park it
        place(done, kPending, rem);
        s = std::min(s, done);
        rem = l < n ? share(l) : 0;
        break;
      }
      if (l >= n) {  // unreachable with exact sums; keep the cell whole
        place(done, done, ~std::uint64_t(0));
        break;
      }
      place(done, l, rem);
      rem = share(l) - (kCell - rem);
    }
  }
  // Left over: full cells (exactly 2^64 units) keep themselves; so would small cells
  // (all cells from s on that are not big) if the big ones ran out first, which exact sums rule out.
  for (std::size_t k = std::min(s, l); k < n; ++k) {
    if (table[k].alias == kLarge) finishBig(k);
    if (table[k].alias == kLarge || table[k].alias == kPending || k >= s) place(k, k, ~std::uint64_t(0));
  }
}

AliasCells buildAliasTable(std::span<const float> weights) {
  PopulatedArray<AliasCell> table(weights.size());
  for (std::size_t k = 0; k < weights.size(); ++k) table[k].probability = weights[k];
  buildAliasTableInPlace(table, 0);
  return AliasCells(table);
}

std::vector<AliasUnits> aliasShares(std::span<const AliasCell> table) {
  // Sums of 2^-64 units, exact in 128 bits: cell k keeps T_k and gives 2^64 - T_k
  // to its alias (a cell aliased to itself keeps everything).
  const std::size_t n = table.size();
  std::vector<u128> units(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const AliasCell& c = table[k];
    if (c.alias == k) {
      units[k] += kCell;
      continue;
    }
    const u128 t = threshold(c);
    units[k] += t;
    units[c.alias] += kCell - t;
  }
  return units;
}

std::vector<double> aliasProbabilities(std::span<const AliasCell> table) {
  const std::size_t n = table.size();
  const std::vector<u128> units = aliasShares(table);
  std::vector<double> p(n);
  const double scale = std::ldexp(1.0, -64) / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = toDouble(units[k]) * scale;
  return p;
}

std::uint32_t aliasIndex(std::uint32_t hi, std::uint32_t lo, std::uint32_t n) {
  const u128 r = (u128(hi) << 32) | lo;
  return static_cast<std::uint32_t>((r * n) >> 64);
}

std::uint32_t aliasSelect(std::span<const AliasCell> table, std::uint32_t index, std::uint32_t coinHi,
                          std::uint32_t coinLo) {
  const AliasCell& c = table[index];
  const std::uint64_t coin = (std::uint64_t(coinHi) << 32) | coinLo;
  return coin < threshold(c) ? index : c.alias;
}

}  // namespace ibl
