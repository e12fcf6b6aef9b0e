#include "envmap/env_distribution.hpp"

#include <algorithm>
#include <cmath>

#include "core/hash.hpp"
#include "core/parallel.hpp"

namespace ibl {

namespace {

// Integral of the solid-angle element over [0,x] x [0,y] of the face plane (as cube.cpp).
double areaElement(double x, double y) {
  return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0));
}

// Texel solid angles of one face (all faces alike), from the corner formula. A face is
// symmetric under i -> F-1-i and j -> F-1-j, so only the top-left quadrant is stored
// (8 MB for F = 2048) and computed, in parallel: (F/2 + 1)^2 atan2 calls instead of 4 per texel.
// Not cube::FaceSolidAngles: that one keeps every corner so that its values equal
// texelSolidAngle to the bit (the convolution's texels rely on it), while the mirrored corners
// here can differ from those in the last bit; one table for both would change either the
// convolution's sums or every .envcdf's probabilities.
class FaceSolidAngles {
 public:
  FaceSolidAngles(int F, int threads) : F_(F), h_((std::size_t(F) + 1) / 2), omega_(h_ * h_) {
    const std::size_t n1 = h_ + 1;
    PopulatedArray<double> corner(n1 * n1);  // corners (x, y) = 2 (u, v) / F - 1, u, v <= h
    parallelFor(n1, threads, [&](std::size_t v0, std::size_t v1) {
      for (std::size_t v = v0; v < v1; ++v)
        for (std::size_t u = 0; u < n1; ++u)
          corner[v * n1 + u] = areaElement(2.0 * double(u) / F - 1.0, 2.0 * double(v) / F - 1.0);
    });
    parallelFor(h_, threads, [&](std::size_t j0, std::size_t j1) {
      for (std::size_t j = j0; j < j1; ++j) {
        const double* above = &corner[j * n1];
        const double* below = above + n1;
        for (std::size_t i = 0; i < h_; ++i) omega_[j * h_ + i] = above[i] - below[i] - above[i + 1] + below[i + 1];
      }
    });
  }
  // The quadrant row of texel row j: texel i's solid angle is row[column(i)].
  const double* row(std::size_t j) const { return &omega_[std::min(j, F_ - 1 - j) * h_]; }
  std::size_t column(std::size_t i) const { return std::min(i, F_ - 1 - i); }

 private:
  std::size_t F_, h_;
  PopulatedArray<double> omega_;
};

glm::vec3 faceDirectionF(int face, float a, float b) {
  switch (face) {
    case 0:
      return {1.0f, -b, -a};
    case 1:
      return {-1.0f, -b, a};
    case 2:
      return {a, 1.0f, b};
    case 3:
      return {a, -1.0f, -b};
    case 4:
      return {a, -b, 1.0f};
    default:
      return {-a, -b, -1.0f};
  }
}

// Float twin of cube::faceCoordOf (and of envFaceCoord in the shader).
void faceCoordF(glm::vec3 d, int& face, float& a, float& b) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ax >= ay && ax >= az) {
    face = d.x >= 0 ? 0 : 1;
    a = (d.x >= 0 ? -d.z : d.z) / ax;
    b = -d.y / ax;
  } else if (ay >= az) {
    face = d.y >= 0 ? 2 : 3;
    a = d.x / ay;
    b = (d.y >= 0 ? d.z : -d.z) / ay;
  } else {
    face = d.z >= 0 ? 4 : 5;
    a = (d.z >= 0 ? d.x : -d.x) / az;
    b = -d.y / az;
  }
}

int texelIndexF(float a, int F) {
  const int k = static_cast<int>((a + 1.0f) * 0.5f * static_cast<float>(F));
  return k < 0 ? 0 : (k > F - 1 ? F - 1 : k);
}

constexpr float kInvFourPi = 0.0795774715459476678f;

}  // namespace

// Each face row hashed on its own (in parallel, fnv1a64Lanes), the row hashes combined in order.
std::uint64_t cubeHash(const CubeMap& cube) {
  const std::size_t F = static_cast<std::size_t>(cube.faceSize), rowFloats = F * cube.channels;
  std::vector<std::uint64_t> rowHash(cube::kFaces * F);
  parallelFor(rowHash.size(), 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t r = begin; r < end; ++r)
      rowHash[r] = fnv1a64Lanes(&cube.faces[r / F][(r % F) * rowFloats], rowFloats);
  });
  const std::uint32_t head[2] = {static_cast<std::uint32_t>(cube.faceSize), static_cast<std::uint32_t>(cube.channels)};
  std::uint64_t h = fnv1a64Words(head, 2);
  for (std::uint64_t r : rowHash) {
    const std::uint32_t halves[2] = {static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(r >> 32)};
    h = fnv1a64Words(halves, 2, h);
  }
  return h;
}

namespace {

struct WeightSums {
  double total = 0;    // sum of m * Omega (uncompensated), in double
  double mean = 0;     // the mean subtracted (0 without compensation)
  double sampled = 0;  // sum of the float weights written
};

// The target weight of every texel k, rounded to float, handed to put(k, w) (from several
// threads, each k once). Row sums are added in row order, so the sums do not depend on threads.
template <class Put>
WeightSums computeWeights(const CubeMap& cube, const EnvBuildOptions& options, Put put) {
  const std::size_t F = static_cast<std::size_t>(cube.faceSize);
  const int threads = resolveThreadCount(options.threads);
  const FaceSolidAngles omega(cube.faceSize, threads);
  const std::size_t rows = static_cast<std::size_t>(cube::kFaces) * F;
  const int ch = cube.channels;
  std::vector<double> power(rows, 0.0), sampled(rows, 0.0);
  // One pass: m * Omega per texel and the power per row; compensation needs the mean
  // first, so it makes a second pass over the measures.
  auto pass = [&](double mean, bool compensate) {
    parallelFor(rows, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t row = begin; row < end; ++row) {
        const float* t = &cube.faces[row / F][(row % F) * F * ch];
        const double* o = omega.row(row % F);
        double sum = 0, sumF = 0;
        for (std::size_t i = 0; i < F; ++i) {
          const double m = texelMeasure(t + i * ch, ch, options.weighting), om = o[omega.column(i)];
          sum += m * om;
          const float w = static_cast<float>((compensate ? std::max(m - mean, 0.0) : m) * om);
          sumF += w;
          put(row * F + i, w);
        }
        power[row] = sum, sampled[row] = sumF;
      }
    });
  };
  pass(0.0, false);
  WeightSums sums;
  for (double v : power) sums.total += v;
  // Karlik et al. 2019: subtract the mean, clamp at zero (texels at or under the mean get nothing).
  if (options.misCompensation) {
    sums.mean = sums.total / (4.0 * M_PI);
    pass(sums.mean, true);
  }
  for (double v : sampled) sums.sampled += v;
  return sums;
}

}  // namespace

PopulatedArray<float> texelWeights(const CubeMap& cube, const EnvBuildOptions& options, double* meanOut,
                                   double* totalOut) {
  PopulatedArray<float> w(std::size_t(cube::kFaces) * cube.faceSize * cube.faceSize);
  const WeightSums sums = computeWeights(cube, options, [&](std::size_t k, float v) { w[k] = v; });
  if (meanOut) *meanOut = sums.mean;
  if (totalOut) *totalOut = sums.total;
  return w;
}

EnvDistribution buildEnvDistribution(const CubeMap& cube, const std::string& source, const EnvBuildOptions& options) {
  EnvDistribution dist;
  EnvDistributionInfo& info = dist.info;
  info.source = source;
  info.sourceHash = cubeHash(cube);
  info.faceSize = cube.faceSize;
  info.channels = cube.channels;
  info.weighting = options.weighting;
  info.misCompensated = options.misCompensation;
  info.buildOptions =
      "--weight " + weightingName(options.weighting) + (options.misCompensation ? " --mis-compensation" : "");
  // The weights go straight into the cells' probability fields, where the in-place
  // builder expects them: no separate 100 MB weight array for a 2048-face cube.
  PopulatedArray<AliasCell> cells(std::size_t(cube::kFaces) * cube.faceSize * cube.faceSize);
  const WeightSums sums = computeWeights(cube, options, [&](std::size_t k, float v) { cells[k].probability = v; });
  info.compensationMean = sums.mean;
  info.totalPower = sums.total;
  info.sampledPower = sums.sampled;
  if (!info.uniformFallback()) {
    buildAliasTableInPlace(cells, options.threads);
    dist.table = AliasCells(cells);
  }
  return dist;
}

float texelDensity(float probability, int faceSize, float a, float b) {
  const float r2 = 1.0f + a * a + b * b;
  const float F = static_cast<float>(faceSize);
  return probability * (F * F * 0.25f) * (r2 * std::sqrt(r2));
}

EnvSample sampleEnv(const EnvDistribution& dist, const rng::U4& bits, glm::vec2 u) {
  EnvSample s;
  const int F = dist.info.faceSize;
  if (dist.info.uniformFallback()) {
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 6.28318530717958648f * u.y;
    s.direction = {r * std::cos(phi), r * std::sin(phi), z};
    s.pdf = kInvFourPi;
    int face;
    float a, b;
    faceCoordF(s.direction, face, a, b);
    s.face = face, s.i = texelIndexF(a, F), s.j = texelIndexF(b, F);
    return s;
  }
  const auto n = static_cast<std::uint32_t>(dist.table.size());
  const std::uint32_t k = aliasSelect(dist.table, aliasIndex(bits[0], bits[1], n), bits[2], bits[3]);
  const std::uint32_t perFace = std::uint32_t(F) * std::uint32_t(F);
  s.face = static_cast<int>(k / perFace);
  s.j = static_cast<int>((k % perFace) / std::uint32_t(F));
  s.i = static_cast<int>(k % std::uint32_t(F));
  const float a = -1.0f + 2.0f * (static_cast<float>(s.i) + u.x) / static_cast<float>(F);
  const float b = -1.0f + 2.0f * (static_cast<float>(s.j) + u.y) / static_cast<float>(F);
  s.direction = glm::normalize(faceDirectionF(s.face, a, b));
  s.pdf = texelDensity(dist.table[k].probability, F, a, b);
  return s;
}

float pdfEnv(const EnvDistribution& dist, glm::vec3 direction) {
  if (dist.info.uniformFallback()) return kInvFourPi;
  const int F = dist.info.faceSize;
  int face;
  float a, b;
  faceCoordF(direction, face, a, b);
  const std::size_t k = (std::size_t(face) * F + texelIndexF(b, F)) * F + texelIndexF(a, F);
  return texelDensity(dist.table[k].probability, F, a, b);
}

}  // namespace ibl
