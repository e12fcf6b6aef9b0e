#pragma once
// FNV-1a 64 (Fowler, Noll, Vo) applied to 32-bit words instead of bytes: four
// times fewer serial multiplies, so hashing a 2048-face cube (300 MB) stays
// well under the time it takes to load it. Caches use it to recognise the map
// they were built from; it is not a cryptographic hash.
#include <cstddef>
#include <cstdint>

namespace ibl {

inline constexpr std::uint64_t kFnvOffset64 = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnvPrime64 = 0x100000001b3ull;

// Plain FNV-1a 64 over bytes (small inputs: source texts, cache payloads).
std::uint64_t fnv1a64Bytes(const void* bytes, std::size_t n, std::uint64_t h = kFnvOffset64);
// Continues hash h over n 32-bit words.
std::uint64_t fnv1a64Words(const std::uint32_t* words, std::size_t n, std::uint64_t h = kFnvOffset64);
// fnv1a64Words over a byte buffer read as 32-bit words (its size must be a multiple of 4;
// the buffer need not be aligned): measured tables hash their files this way.
std::uint64_t fnv1a64WordBytes(const void* bytes, std::size_t n, std::uint64_t h = kFnvOffset64);
// The same over floats, by their bit patterns (so -0 and 0 differ, as the files do).
std::uint64_t fnv1a64Floats(const float* values, std::size_t n, std::uint64_t h = kFnvOffset64);
// Four interleaved FNV-1a 64 lanes over the floats' bit patterns (word k goes to lane k % 4),
// combined by fnv1a64Words over the lanes' halves: four independent multiply chains run
// in parallel in the core, so a block hashes ~4x faster than one chain. A change of any
// single word changes its lane, and so the result (each FNV step is a bijection).
std::uint64_t fnv1a64Lanes(const float* values, std::size_t n);

}  // namespace ibl
