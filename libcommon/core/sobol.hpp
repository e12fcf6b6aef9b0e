#pragma once
// Owen-scrambled, shuffled Sobol points (Burley 2020, "Practical Hash-based Owen
// Scrambling", JCGT 9(4)): the same integers as shaders/common/sobol.glsl, so tests can
// check the shader against it and the sequence's properties on the CPU.
#include <array>
#include <cstdint>

namespace ibl::sobol {

constexpr std::uint32_t reverseBits(std::uint32_t v) {
  v = ((v >> 1u) & 0x55555555u) | ((v & 0x55555555u) << 1u);
  v = ((v >> 2u) & 0x33333333u) | ((v & 0x33333333u) << 2u);
  v = ((v >> 4u) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4u);
  v = ((v >> 8u) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8u);
  return (v >> 16u) | (v << 16u);
}

// Sobol dimension 1, bit-reversed: bit j = XOR of the index bits i with j a subset of i.
constexpr std::uint32_t sobol1Reversed(std::uint32_t i) {
  i ^= (i >> 1u) & 0x55555555u;
  i ^= (i >> 2u) & 0x33333333u;
  i ^= (i >> 4u) & 0x0f0f0f0fu;
  i ^= (i >> 8u) & 0x00ff00ffu;
  i ^= (i >> 16u) & 0x0000ffffu;
  return i;
}

// Bit k changes by a function of bits 0..k-1 only: a nested scramble in reversed digits.
constexpr std::uint32_t owenPermuteReversed(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3a6c9e4cu;
  x += seed;
  x *= (seed >> 15u) | 1u;
  x ^= x * 0x72d5b0e6u;
  x += seed >> 7u;
  x ^= x * 0x19f3a7b2u;
  return x;
}

// Nested uniform scramble of a 32-bit fraction (or of an index's digits): bit k from the
// top flipped by a hash of the bits above it.
constexpr std::uint32_t owenScramble(std::uint32_t v, std::uint32_t seed) {
  return reverseBits(owenPermuteReversed(reverseBits(v), seed));
}

using U2 = std::array<std::uint32_t, 2>;

// Unscrambled Sobol dimensions 0 and 1: a (0, 2)-sequence in base 2.
constexpr U2 sobol2(std::uint32_t i) {
  return {reverseBits(i), reverseBits(sobol1Reversed(i))};
}

// The shuffled (seeds[0]) and scrambled (seeds[1], seeds[2]) point of index i.
constexpr U2 sobolOwen2(std::uint32_t i, const std::array<std::uint32_t, 3>& seeds) {
  const std::uint32_t j = owenScramble(i, seeds[0]);
  return {reverseBits(owenPermuteReversed(j, seeds[1])), reverseBits(owenPermuteReversed(sobol1Reversed(j), seeds[2]))};
}

}  // namespace ibl::sobol
