#include "envmap/cube_to_latlong.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "envmap/latlong.hpp"

namespace ibl {

namespace {
constexpr double kPi = latlong::kPi;
constexpr int kMaxChannels = 4;
}  // namespace

int subsamplesPerAxis(double texelAngle, double sourceAngle) {
  const double k = std::ceil(texelAngle / sourceAngle - 1e-6);
  return static_cast<int>(std::clamp(k, 1.0, 32.0));
}

namespace {

// A texel of `face` addressed by integer indices that may fall one step
// outside the face: those come from the neighbouring face, found through the
// direction of the virtual texel centre on the extended face plane.
const float* fetchExtended(const CubeMap& cube, int face, int i, int j) {
  const int F = cube.faceSize;
  if (i >= 0 && i < F && j >= 0 && j < F) return cube.texel(face, i, j);
  const double a = 2.0 * (i + 0.5) / F - 1.0, b = 2.0 * (j + 0.5) / F - 1.0;
  const cube::Texel t = cube::texelOf(cube::faceDirection(face, a, b), F);
  return cube.texel(t.face, t.i, t.j);
}

}  // namespace

void sampleCubeBilinear(const CubeMap& cube, const glm::dvec3& d, float* out) {
  const int F = cube.faceSize, C = cube.channels;
  const cube::FaceCoord fc = cube::faceCoordOf(d);
  const double x = (fc.a + 1.0) * 0.5 * F - 0.5, y = (fc.b + 1.0) * 0.5 * F - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  const int i0 = static_cast<int>(fx), j0 = static_cast<int>(fy);
  const float* p00 = fetchExtended(cube, fc.face, i0, j0);
  const float* p10 = fetchExtended(cube, fc.face, i0 + 1, j0);
  const float* p01 = fetchExtended(cube, fc.face, i0, j0 + 1);
  const float* p11 = fetchExtended(cube, fc.face, i0 + 1, j0 + 1);
  const double w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty, w11 = tx * ty;
  for (int c = 0; c < C; ++c) out[c] = static_cast<float>(w00 * p00[c] + w10 * p10[c] + w01 * p01[c] + w11 * p11[c]);
}

Image cubeToLatlong(const CubeMap& cube, int width, int threads) {
  const int W = width, H = width / 2, C = cube.channels;
  Image out(W, H, C);
  const double texelAngle = kPi / H;
  const double cubeTexelAngle = 2.0 / cube.faceSize;  // at a face centre, the coarsest
  const int K = subsamplesPerAxis(texelAngle, cubeTexelAngle);
  parallelFor(static_cast<std::size_t>(H), threads, [&](std::size_t begin, std::size_t end) {
    float sample[kMaxChannels];
    double acc[kMaxChannels];
    for (std::size_t j = begin; j < end; ++j) {
      for (int i = 0; i < W; ++i) {
        std::fill(acc, acc + C, 0.0);
        double wsum = 0.0;
        for (int q = 0; q < K; ++q) {
          const double v = (j + (q + 0.5) / K) / H;
          const double w = std::sin(kPi * v);  // solid angle per unit (u, v) area
          for (int p = 0; p < K; ++p) {
            const double u = (i + (p + 0.5) / K) / W;
            sampleCubeBilinear(cube, latlong::direction(u, v), sample);
            for (int c = 0; c < C; ++c) acc[c] += w * sample[c];
            wsum += w;
          }
        }
        for (int c = 0; c < C; ++c) out.at(i, static_cast<int>(j), c) = static_cast<float>(acc[c] / wsum);
      }
    }
  });
  return out;
}

}  // namespace ibl
