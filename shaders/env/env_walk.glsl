// The environment table walked in a space-filling order (libcommon/envmap/env_walk.hpp, the
// CPU twin; docs/samplers.md): entry h of ibl_uEnvWalk is (prefix bits 95..64, 63..32, 31..0,
// texel index k), the prefix the sum of the alias table's shares (units of 2^-64 cell) of the
// entries before h along a Hilbert curve over each face; after the n entries, the guide table
// (four entry numbers a texel). ibl_envWalkTexel inverts it.
uniform usampler2D ibl_uEnvWalk;
uniform uint ibl_uEnvWalkCount;  // n, the table's cells
uniform int ibl_uEnvWalkWidthBits;
uniform int ibl_uEnvWalkGuideBits;  // the guide has 2^bits entries, 2^bits <= n

uvec4 ibl_envWalkEntry(uint h) {
  uint mask = (1u << uint(ibl_uEnvWalkWidthBits)) - 1u;
  return texelFetch(ibl_uEnvWalk, ivec2(int(h & mask), int(h >> uint(ibl_uEnvWalkWidthBits))), 0);
}

// guide[j]: the entry of the smallest v whose top ibl_uEnvWalkGuideBits bits are j.
uint ibl_envWalkGuide(uint j) {
  return ibl_envWalkEntry(ibl_uEnvWalkCount + (j >> 2u))[j & 3u];
}

// a <= b for 96-bit values, the top word first.
bool ibl_lessEqual96(uvec3 a, uvec3 b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z <= b.z;
}

// The texel index a 96-bit uniform v (v.x the top word) selects: the walk entry whose share
// interval holds t = floor(v n / 2^32), by binary search between the guide's two entries for
// v's top bits (a step or two on a smooth map; at most 32: far below llvmpipe's loop limit).
uint ibl_envWalkTexel(uvec3 v) {
  uint n = ibl_uEnvWalkCount;
  uint h0, l0, h1, l1, h2, l2, c1, c2, c3;
  umulExtended(v.z, n, h0, l0);
  umulExtended(v.y, n, h1, l1);
  umulExtended(v.x, n, h2, l2);
  uint w1 = uaddCarry(h0, l1, c1);
  uint w2 = uaddCarry(h1, l2, c2);
  w2 = uaddCarry(w2, c1, c3);
  uvec3 t = uvec3(h2 + c2 + c3, w2, w1);
  uint guideBits = uint(ibl_uEnvWalkGuideBits);
  uint j = guideBits == 0u ? 0u : v.x >> (32u - guideBits);
  uint lo = ibl_envWalkGuide(j);
  uint hi = j + 1u < (1u << guideBits) ? min(ibl_envWalkGuide(j + 1u) + 1u, n) : n;
  while (hi - lo > 1u) {
    uint mid = (lo + hi) >> 1u;
    if (ibl_lessEqual96(ibl_envWalkEntry(mid).xyz, t))
      lo = mid;
    else
      hi = mid;
  }
  return ibl_envWalkEntry(lo).w;
}
