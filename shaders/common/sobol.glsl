// Owen-scrambled, shuffled Sobol points (Burley 2020, "Practical Hash-based Owen
// Scrambling", JCGT 9(4)), the same integers as libcommon/core/sobol.hpp.
// A 2D point of sequence index i with seeds (shuffle, x, y):
//   j = ibl_owenScramble(i, shuffle)        the index's own nested scramble: aligned blocks of
//                                           2^k indices go to aligned blocks, so any 2^k-aligned
//                                           run of i stays a (0, k, 2)-net;
//   (ibl_owenScramble(sobol0(j), x), ibl_owenScramble(sobol1(j), y)).
// Sobol dimensions 0 and 1 together are a (0, 2)-sequence in base 2; further dimensions are
// more such pairs with independent seeds ("padding by shuffling"). Each output bit k (from the
// top) is flipped by a hash of the bits above it: a hashed nested uniform scramble.

// Sobol dimension 1 in bit-reversed form: bit j = XOR of index bits i with j a subset of i
// (Pascal's matrix mod 2, Lucas), i.e. the superset-sum transform over GF(2), 5 steps.
uint ibl_sobol1Reversed(uint i) {
  i ^= (i >> 1u) & 0x55555555u;
  i ^= (i >> 2u) & 0x33333333u;
  i ^= (i >> 4u) & 0x0f0f0f0fu;
  i ^= (i >> 8u) & 0x00ff00ffu;
  i ^= (i >> 16u) & 0x0000ffffu;
  return i;
}

// A bijection of x in which bit k changes by a function of bits 0..k-1 only (adding, multiplying
// by an odd number and x ^= x * even all have that form), keyed by seed: in bit-reversed
// digits, a nested scramble in the way of Laine and Karras 2011. Constants are our own; the
// tests check that each level's flips are fair coins, independent across prefixes and seeds.
uint ibl_owenPermuteReversed(uint x, uint seed) {
  x ^= x * 0x3a6c9e4cu;
  x += seed;
  x *= (seed >> 15u) | 1u;
  x ^= x * 0x72d5b0e6u;
  x += seed >> 7u;
  x ^= x * 0x19f3a7b2u;
  return x;
}

uint ibl_owenScramble(uint v, uint seed) {
  return bitfieldReverse(ibl_owenPermuteReversed(bitfieldReverse(v), seed));
}

// Unscrambled Sobol dimensions 0 and 1 of index i, as 32-bit fractions.
uvec2 ibl_sobol2(uint i) {
  return uvec2(bitfieldReverse(i), bitfieldReverse(ibl_sobol1Reversed(i)));
}

// The shuffled, scrambled 2D point of index i (seeds: shuffle, x scramble, y scramble).
uvec2 ibl_sobolOwen2(uint i, uvec3 seeds) {
  uint j = ibl_owenScramble(i, seeds.x);
  // owenScramble(sobol0(j)) = reverse(permute(j)): sobol0 is already the reversed index.
  return uvec2(bitfieldReverse(ibl_owenPermuteReversed(j, seeds.y)),
               bitfieldReverse(ibl_owenPermuteReversed(ibl_sobol1Reversed(j), seeds.z)));
}
