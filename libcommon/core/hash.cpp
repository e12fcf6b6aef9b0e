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
