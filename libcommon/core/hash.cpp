#include "core/hash.hpp"

#include <algorithm>
#include <cstring>

namespace ibl {

std::uint64_t fnv1a64Bytes(const void* bytes, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  for (std::size_t k = 0; k < n; ++k) {
    h ^= p[k];
    h *= kFnvPrime64;
  }
  return h;
}

std::uint64_t fnv1a64Words(const std::uint32_t* words, std::size_t n, std::uint64_t h) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= words[k];
    h *= kFnvPrime64;
  }
  return h;
}

std::uint64_t fnv1a64Floats(const float* values, std::size_t n, std::uint64_t h) {
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t w;
    std::memcpy(&w, values + k, sizeof w);
    h ^= w;
    h *= kFnvPrime64;
  }
  return h;
}

std::uint64_t fnv1a64Lanes(const float* values, std::size_t n) {
  std::uint64_t lane[4] = {kFnvOffset64, kFnvOffset64, kFnvOffset64, kFnvOffset64};
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    std::uint32_t w[4];
    std::memcpy(w, values + k, sizeof w);
    for (int l = 0; l < 4; ++l) lane[l] = (lane[l] ^ w[l]) * kFnvPrime64;
  }
  for (int l = 0; k < n; ++k, ++l) {
    std::uint32_t w;
    std::memcpy(&w, values + k, sizeof w);
    lane[l] = (lane[l] ^ w) * kFnvPrime64;
  }
  std::uint32_t halves[8];
  for (int l = 0; l < 4; ++l) {
    halves[2 * l] = static_cast<std::uint32_t>(lane[l]);
    halves[2 * l + 1] = static_cast<std::uint32_t>(lane[l] >> 32);
  }
  return fnv1a64Words(halves, 8);
}

std::uint64_t fnv1a64WordBytes(const void* bytes, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  std::uint32_t block[4096];  // copied: the words of an arbitrary buffer may be unaligned
  for (std::size_t at = 0; at < n; at += sizeof block) {
    const std::size_t m = std::min(sizeof block, n - at);
    std::memcpy(block, p + at, m);
    h = fnv1a64Words(block, m / 4, h);
  }
  return h;
}

}  // namespace ibl
