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

// Texel solid angles of one face (all faces alike), from corner rows computed once each:
// (F+1)^2 atan2 calls instead of 4 per texel, and no corner grid in memory.
PopulatedArray<double> faceSolidAngles(int F) {
  const std::size_t n1 = std::size_t(F) + 1;
  std::vector<double> above(n1), below(n1);
  auto cornerRow = [&](std::vector<double>& row, std::size_t y) {
    for (std::size_t x = 0; x < n1; ++x) row[x] = areaElement(2.0 * double(x) / F - 1.0, 2.0 * double(y) / F - 1.0);
  };
  PopulatedArray<double> omega(std::size_t(F) * F);
  cornerRow(above, 0);
  for (std::size_t j = 0; j < std::size_t(F); ++j) {
    cornerRow(below, j + 1);
    for (std::size_t i = 0; i < std::size_t(F); ++i)
      omega[j * F + i] = above[i] - below[i] - above[i + 1] + below[i + 1];
    std::swap(above, below);
  }
  return omega;
}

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

std::uint64_t cubeHash(const CubeMap& cube) {
  const std::uint32_t head[2] = {static_cast<std::uint32_t>(cube.faceSize), static_cast<std::uint32_t>(cube.channels)};
  std::uint64_t h = fnv1a64Words(head, 2);
  for (const auto& face : cube.faces) h = fnv1a64Floats(face.data(), face.size(), h);
  return h;
}

PopulatedArray<float> texelWeights(const CubeMap& cube, const EnvBuildOptions& options, double* meanOut,
                                   double* totalOut) {
  const int F = cube.faceSize;
  const std::size_t perFace = std::size_t(F) * F;
  const PopulatedArray<double> omega = faceSolidAngles(F);
  const int threads = resolveThreadCount(options.threads);
  const std::size_t rows = static_cast<std::size_t>(cube::kFaces) * F;
  PopulatedArray<float> w(cube::kFaces * perFace);
  std::vector<double> partial(rows, 0.0);  // the power of each face row
  // One pass: m * Omega per texel and the power per row; compensation needs the mean
  // first, so it makes a second pass over the measures.
  parallelFor(rows, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t row = begin; row < end; ++row) {
      const float* t = &cube.faces[row / F][(row % F) * F * cube.channels];
      const double* o = &omega[(row % F) * F];
      float* out = &w[row * F];
      double sum = 0;
      for (int i = 0; i < F; ++i) {
        const double m = texelMeasure(t + i * cube.channels, cube.channels, options.weighting);
        sum += m * o[i];
        out[i] = static_cast<float>(m * o[i]);
      }
      partial[row] = sum;
    }
  });
  double total = 0;
  for (double v : partial) total += v;
  // Karlik et al. 2019: subtract the mean, clamp at zero (texels at or under the mean get nothing).
  const double mean = options.misCompensation ? total / (4.0 * M_PI) : 0.0;
  if (options.misCompensation) {
    parallelFor(rows, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t row = begin; row < end; ++row) {
        const float* t = &cube.faces[row / F][(row % F) * F * cube.channels];
        const double* o = &omega[(row % F) * F];
        float* out = &w[row * F];
        for (int i = 0; i < F; ++i) {
          const double m = texelMeasure(t + i * cube.channels, cube.channels, options.weighting);
          out[i] = static_cast<float>(std::max(m - mean, 0.0) * o[i]);
        }
      }
    });
  }
  if (meanOut) *meanOut = mean;
  if (totalOut) *totalOut = total;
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
  const PopulatedArray<float> w = texelWeights(cube, options, &info.compensationMean, &info.totalPower);
  double sum = 0;
  for (float v : w) sum += v;
  info.sampledPower = sum;
  if (!info.uniformFallback()) dist.table = buildAliasTable(w);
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
