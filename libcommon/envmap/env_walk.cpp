#include "envmap/env_walk.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "envmap/alias_table.hpp"

namespace ibl {

namespace {

using u128 = unsigned __int128;

// Position d along the Hilbert curve over a side x side grid (side a power of two) to (x, y).
std::array<std::uint32_t, 2> hilbertPoint(std::uint32_t side, std::uint64_t d) {
  std::uint32_t x = 0, y = 0;
  for (std::uint32_t s = 1; s < side; s *= 2) {
    const std::uint32_t rx = 1u & static_cast<std::uint32_t>(d / 2);
    const std::uint32_t ry = 1u & static_cast<std::uint32_t>(d ^ rx);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
    x += s * rx;
    y += s * ry;
    d /= 4;
  }
  return {x, y};
}

u128 prefixOf(const EnvWalkEntry& e) {
  return (u128(e[0]) << 64) | (u128(e[1]) << 32) | e[2];
}

}  // namespace

std::vector<std::uint32_t> envWalkOrder(int faceSize) {
  const auto f = static_cast<std::uint32_t>(faceSize);
  const std::uint32_t side = std::bit_ceil(f);
  std::vector<std::uint32_t> order;
  order.reserve(std::size_t(6) * f * f);
  for (std::uint32_t face = 0; face < 6; ++face)
    for (std::uint64_t d = 0; d < std::uint64_t(side) * side; ++d) {
      const auto [i, j] = hilbertPoint(side, d);
      if (i < f && j < f) order.push_back((face * f + j) * f + i);
    }
  return order;
}

std::vector<EnvWalkEntry> buildEnvWalk(std::span<const AliasCell> table, int faceSize) {
  if (table.size() != std::size_t(6) * faceSize * faceSize)
    throw std::invalid_argument("buildEnvWalk: the table does not have 6 F^2 cells");
  const std::vector<AliasUnits> shares = aliasShares(table);
  const std::vector<std::uint32_t> order = envWalkOrder(faceSize);
  std::vector<EnvWalkEntry> walk(order.size());
  u128 prefix = 0;
  for (std::size_t h = 0; h < order.size(); ++h) {
    walk[h] = {static_cast<std::uint32_t>(prefix >> 64), static_cast<std::uint32_t>(prefix >> 32),
               static_cast<std::uint32_t>(prefix), order[h]};
    prefix += shares[order[h]];
  }
  return walk;
}

std::uint32_t envWalkEntry(std::span<const EnvWalkEntry> walk, const std::array<std::uint32_t, 3>& v) {
  const auto n = static_cast<std::uint32_t>(walk.size());
  const u128 value = (u128(v[0]) << 64) | (u128(v[1]) << 32) | v[2];
  const u128 t = (value * n) >> 32;  // < 2^96 * 2^32 / 2^32: no overflow in 128 bits
  // The last entry whose prefix is <= t: its interval [prefix, next prefix) holds t (an entry
  // of share 0 has an empty interval and is never the last such).
  std::uint32_t lo = 0, hi = n;
  while (hi - lo > 1) {
    const std::uint32_t mid = (lo + hi) / 2;
    if (prefixOf(walk[mid]) <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

std::uint32_t envWalkTexel(std::span<const EnvWalkEntry> walk, const std::array<std::uint32_t, 3>& v) {
  return walk[envWalkEntry(walk, v)][3];
}

int envWalkGuideBits(std::size_t entries) {
  return std::min(16, static_cast<int>(std::bit_width(entries)) - 1);
}

std::vector<std::uint32_t> buildEnvWalkGuide(std::span<const EnvWalkEntry> walk, int guideBits) {
  std::vector<std::uint32_t> guide(std::size_t(1) << guideBits);
  for (std::size_t j = 0; j < guide.size(); ++j) {
    const u128 v = u128(j) << (96 - guideBits);
    guide[j] = envWalkEntry(walk, {static_cast<std::uint32_t>(v >> 64), static_cast<std::uint32_t>(v >> 32),
                                   static_cast<std::uint32_t>(v)});
  }
  return guide;
}

}  // namespace ibl
