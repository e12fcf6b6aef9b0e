// Environment importance sampling from an envcdf table (docs/envcdf.md), the
// GPU twin of libcommon/envmap/env_distribution.cpp: same integers, same floats.
//
// Needs (set by ibl::gl::EnvSamplingTextures::bind):
//   ibl_uEnvTable    usampler2DArray, RGBA32UI, F x F x 6 (layer = face, row j, column i):
//                (alias, threshold hi, threshold lo, floatBits(texel probability))
//   ibl_uEnvFaceSize int F
//   ibl_uEnvUniform  bool: the map has no power; sample the sphere uniformly, pdf 1/(4 pi)
//
// ibl_sampleEnv(bits, u): bits = 4 random uints (64-bit texel index, 64-bit alias coin),
// u = 2 floats in (0, 1) for the position inside the texel. The direction is uniform
// in the texel's square on the face plane, so its solid-angle pdf is
// P_texel * F^2/4 * (1 + a^2 + b^2)^(3/2); ibl_pdfEnv(d) returns that for any direction.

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

ibl_EnvSample ibl_sampleEnv(uvec4 bits, vec2 u) {
  ibl_EnvSample s;
  if (ibl_uEnvUniform) {
    float z = 1.0 - 2.0 * u.x;
    float r = sqrt(max(0.0, 1.0 - z * z));
    float phi = 6.28318530717958648 * u.y;
    s.direction = vec3(r * cos(phi), r * sin(phi), z);
    s.pdf = ibl_kEnvInvFourPi;
    vec2 ab;
    s.face = ibl_envFaceCoord(s.direction, ab);
    s.texel = ibl_envTexelOfCoord(ab);
    return s;
  }
  uint F = uint(ibl_uEnvFaceSize);
  uint perFace = F * F;
  uint n = 6u * perFace;
  // index = floor((hi * 2^32 + lo) * n / 2^64), exactly: every texel reachable, bias <= n / 2^64.
  uint ahi, alo, bhi, blo, carry;
  umulExtended(bits.x, n, ahi, alo);
  umulExtended(bits.y, n, bhi, blo);
  uaddCarry(alo, bhi, carry);
  uint k = ahi + carry;
  ivec3 t = ibl_envTexelOfIndex(k);
  uvec4 cell = texelFetch(ibl_uEnvTable, t, 0);
  bool keep = bits.z < cell.y || (bits.z == cell.y && bits.w < cell.z);
  if (!keep) {
    t = ibl_envTexelOfIndex(cell.x);
    cell = texelFetch(ibl_uEnvTable, t, 0);
  }
  s.face = t.z;
  s.texel = t.xy;
  vec2 ab = -1.0 + 2.0 * (vec2(s.texel) + u) / float(F);
  s.direction = normalize(ibl_envFaceDirection(s.face, ab.x, ab.y));
  s.pdf = ibl_envTexelDensity(uintBitsToFloat(cell.w), ab);
  return s;
}

float ibl_pdfEnv(vec3 d) {
  if (ibl_uEnvUniform) return ibl_kEnvInvFourPi;
  vec2 ab;
  int face = ibl_envFaceCoord(d, ab);
  ivec2 t = ibl_envTexelOfCoord(ab);
  return ibl_envTexelDensity(uintBitsToFloat(texelFetch(ibl_uEnvTable, ivec3(t, face), 0).w), ab);
}
