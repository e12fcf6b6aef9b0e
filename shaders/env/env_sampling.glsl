// Environment importance sampling from an envcdf table (docs/envcdf.md), the
// GPU twin of libcommon/envmap/env_distribution.cpp: same integers, same floats.
//
// Needs (set by ibl::gl::EnvSamplingTextures::bind; ibl_pdfEnvOfTexel also brdf-render's
// cube with the probabilities in alpha, libcommon/render/renderer.cpp):
//   ibl_uEnvTable    usampler2DArray, RGBA32UI, F x F x 6 (layer = face, row j, column i):
//                (alias, threshold hi, threshold lo, floatBits(texel probability))
//   ibl_uEnvFaceSize int F
//   ibl_uEnvUniform  bool: the map has no power; sample the sphere uniformly, pdf 1/(4 pi)
//
// ibl_sampleEnv(bits, u): bits = 4 random uints (64-bit texel index, 64-bit alias coin),
// u = 2 floats in (0, 1) for the position inside the texel. The direction is uniform
// in the texel's square on the face plane, so its solid-angle pdf is
// P_texel * F^2/4 * (1 + a^2 + b^2)^(3/2); ibl_pdfEnv(d) returns that for any direction.

#include "common/random.glsl"

uniform usampler2DArray ibl_uEnvTable;
uniform int ibl_uEnvFaceSize;
uniform bool ibl_uEnvUniform;

struct ibl_EnvSample {
  vec3 direction;  // unit, world frame
  float pdf;       // solid angle
  int face;
  ivec2 texel;     // (i, j)
};

const float ibl_kEnvInvFourPi = 0.0795774715459476678;

vec3 ibl_envFaceDirection(int face, float a, float b) {
  if (face == 0) return vec3(1.0, -b, -a);
  if (face == 1) return vec3(-1.0, -b, a);
  if (face == 2) return vec3(a, 1.0, b);
  if (face == 3) return vec3(a, -1.0, -b);
  if (face == 4) return vec3(a, -b, 1.0);
  return vec3(-a, -b, -1.0);
}

// The face a direction selects (OpenGL's major-axis rule) and its coordinates (a, b).
int ibl_envFaceCoord(vec3 d, out vec2 ab) {
  vec3 m = abs(d);
  if (m.x >= m.y && m.x >= m.z) {
    ab = vec2(d.x >= 0.0 ? -d.z : d.z, -d.y) / m.x;
    return d.x >= 0.0 ? 0 : 1;
  }
  if (m.y >= m.z) {
    ab = vec2(d.x, d.y >= 0.0 ? d.z : -d.z) / m.y;
    return d.y >= 0.0 ? 2 : 3;
  }
  ab = vec2(d.z >= 0.0 ? d.x : -d.x, -d.y) / m.z;
  return d.z >= 0.0 ? 4 : 5;
}

ivec2 ibl_envTexelOfCoord(vec2 ab) {
  ivec2 k = ivec2((ab + 1.0) * 0.5 * float(ibl_uEnvFaceSize));
  return clamp(k, ivec2(0), ivec2(ibl_uEnvFaceSize - 1));
}

float ibl_envTexelDensity(float probability, vec2 ab) {
  float r2 = 1.0 + ab.x * ab.x + ab.y * ab.y;
  float F = float(ibl_uEnvFaceSize);
  return probability * (F * F * 0.25) * (r2 * sqrt(r2));
}

// k = q d + r, exactly, without an integer division: llvmpipe has no vector
// divide and runs / and % lane by lane (bench/render_ceiling.sh measures it).
// For k < 2^31 (n = 6 F^2 with F <= 16384) and q <= 6 F the float quotient has
// an error far below 1, so one correction step makes it exact.
uint ibl_envDivide(uint k, uint d, float invD, out uint r) {
  uint q = uint(float(k) * invD);
  int rem = int(k - q * d);
  if (rem < 0) {
    q -= 1u;
    rem += int(d);
  } else if (rem >= int(d)) {
    q += 1u;
    rem -= int(d);
  }
  r = uint(rem);
  return q;
}

// Texel k of the table (face-major, then row j, then column i): (i, j, face).
ivec3 ibl_envTexelOfIndex(uint k) {
  uint F = uint(ibl_uEnvFaceSize);
  float invF = 1.0 / float(ibl_uEnvFaceSize);
  uint i, j;
  uint row = ibl_envDivide(k, F, invF, i);
  uint face = ibl_envDivide(row, F, invF, j);
  return ivec3(int(i), int(j), int(face));
}

// The table's texel for 4 random uints: k uniform over the 6 F^2 cells (64-bit, exact:
// floor((hi * 2^32 + lo) * n / 2^64), every texel reachable, bias <= n / 2^64), kept when the
// 64-bit coin is under its threshold, else its alias. cell: the cell fetched at k.
ivec3 ibl_envPickTexel(uvec4 bits, out uvec4 cell, out bool kept) {
  uint n = 6u * uint(ibl_uEnvFaceSize) * uint(ibl_uEnvFaceSize);
  uint ahi, alo, bhi, blo, carry;
  umulExtended(bits.x, n, ahi, alo);
  umulExtended(bits.y, n, bhi, blo);
  uaddCarry(alo, bhi, carry);
  ivec3 t = ibl_envTexelOfIndex(ahi + carry);
  cell = texelFetch(ibl_uEnvTable, t, 0);
  kept = bits.z < cell.y || (bits.z == cell.y && bits.w < cell.z);
  return kept ? t : ibl_envTexelOfIndex(cell.x);
}

// The point u of texel t's square on its face plane, as a unit direction; ab its face coordinates.
vec3 ibl_envTexelDirection(ivec3 t, vec2 u, out vec2 ab) {
  ab = -1.0 + 2.0 * (vec2(t.xy) + u) / float(ibl_uEnvFaceSize);
  return normalize(ibl_envFaceDirection(t.z, ab.x, ab.y));
}

vec3 ibl_envUniformDirection(vec2 u) {
  float z = 1.0 - 2.0 * u.x;
  float r = sqrt(max(0.0, 1.0 - z * z));
  float phi = 6.28318530717958648 * u.y;
  return vec3(r * cos(phi), r * sin(phi), z);
}

ibl_EnvSample ibl_sampleEnv(uvec4 bits, vec2 u) {
  ibl_EnvSample s;
  vec2 ab;
  if (ibl_uEnvUniform) {
    s.direction = ibl_envUniformDirection(u);
    s.pdf = ibl_kEnvInvFourPi;
    s.face = ibl_envFaceCoord(s.direction, ab);
    s.texel = ibl_envTexelOfCoord(ab);
    return s;
  }
  uvec4 cell;
  bool kept;
  ivec3 t = ibl_envPickTexel(bits, cell, kept);
  if (!kept) cell = texelFetch(ibl_uEnvTable, t, 0);
  s.face = t.z;
  s.texel = t.xy;
  s.direction = ibl_envTexelDirection(t, u, ab);
  s.pdf = ibl_envTexelDensity(uintBitsToFloat(cell.w), ab);
  return s;
}

// The renderer's fast path: the direction of ibl_sampleEnv without its pdf, so without the
// alias cell's fetch; t receives the texel drawn and ab the direction's face coordinates, so
// the caller reads that texel's radiance and probability (ibl_envTexelCentre) and its density
// (ibl_envTexelDensity). Under the uniform fallback t is (0, 0, -1).
vec3 ibl_sampleEnvDirection(uvec4 bits, vec2 u, out ivec3 t, out vec2 ab) {
  if (ibl_uEnvUniform) {
    t = ivec3(0, 0, -1);
    ab = vec2(0.0);
    return ibl_envUniformDirection(u);
  }
  uvec4 cell;
  bool kept;
  t = ibl_envPickTexel(bits, cell, kept);
  return ibl_envTexelDirection(t, u, ab);
}

// The direction of texel t's centre. A cube lookup there selects t itself under any sub-texel
// addressing precision (the centre is half a texel from every edge), where a lookup at a point
// sampled near an edge may round onto the neighbour and read its radiance and probability.
vec3 ibl_envTexelCentre(ivec3 t) {
  vec2 ab;
  return ibl_envTexelDirection(t, vec2(0.5), ab);
}

// The radiance of texel t that ibl_sampleEnvDirection drew d in (with its ab), and d's density:
// one fetch at the texel's centre, so never a neighbour's; the uniform fallback reads d itself.
vec4 ibl_envDrawnRadiancePdf(samplerCube cube, vec3 d, ivec3 t, vec2 ab) {
  vec4 c = textureLod(cube, ibl_uEnvUniform ? d : ibl_envTexelCentre(t), 0.0);
  return vec4(c.rgb, ibl_uEnvUniform ? ibl_kEnvInvFourPi : ibl_envTexelDensity(c.a, ab));
}

// An independent environment sample from key's random blocks b and b + 1 (common/random.glsl):
// its direction in the environment's frame, and in radiancePdf the drawn texel's radiance and d's
// density (ibl_envDrawnRadiancePdf). The random lists' entries and the probes' own draws.
vec3 ibl_drawEnvSample(samplerCube cube, uvec4 key, uint b, out vec4 radiancePdf) {
  ivec3 t;
  vec2 ab;
  vec3 d = ibl_sampleEnvDirection(ibl_randomBlock(key, b), ibl_unit2(ibl_randomBlock(key, b + 1u)), t, ab);
  radiancePdf = ibl_envDrawnRadiancePdf(cube, d, t, ab);
  return d;
}

// ibl_pdfEnv(d) for unit d, given the probability of the texel the cube lookup picks for d:
// brdf-render uploads each texel's table probability as the radiance cube's alpha, so one
// cube fetch gives the radiance and the pdf. The lookup follows the major-axis rule of
// ibl_envFaceCoord, and for unit d, 1 + a^2 + b^2 = 1 / max|d_i|^2.
float ibl_pdfEnvOfTexel(float probability, vec3 d) {
  if (ibl_uEnvUniform) return ibl_kEnvInvFourPi;
  vec3 m = abs(d);
  float c = max(m.x, max(m.y, m.z));
  float F = float(ibl_uEnvFaceSize);
  return probability * (F * F * 0.25) / (c * c * c);
}

float ibl_pdfEnv(vec3 d) {
  if (ibl_uEnvUniform) return ibl_kEnvInvFourPi;
  vec2 ab;
  int face = ibl_envFaceCoord(d, ab);
  ivec2 t = ibl_envTexelOfCoord(ab);
  return ibl_envTexelDensity(uintBitsToFloat(texelFetch(ibl_uEnvTable, ivec3(t, face), 0).w), ab);
}
