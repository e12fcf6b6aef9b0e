#pragma once
// The environment's importance distribution over cube texels (docs/envcdf.md).
//
// Texel k = (face * F + j) * F + i gets weight m_k * Omega_k: m the chosen
// channel measure (texels are finite and non-negative: latlong2cube's rule),
// Omega the exact texel solid angle. With MIS compensation
// (Karlik et al. 2019, "MIS compensation: optimizing sampling techniques in
// multiple importance sampling") the weight is max(m_k - mean, 0) * Omega_k,
// mean the solid-angle mean of m over the sphere; such a table is for `mis` only.
//
// Sampling picks a texel from the alias table (alias_table.hpp), then a point
// uniformly in the texel's square on the face plane (a, b). The solid-angle
// density is therefore P_k * (F^2 / 4) * (1 + a^2 + b^2)^(3/2): constant in
// face-plane area, varying inside the texel as the plane-to-sphere Jacobian
// dA/dOmega, and pdfEnv returns exactly that for any direction.
//
// A map whose weights sum to zero (all black, or compensated and constant)
// has no table: sampling is uniform over the sphere with pdf 1 / (4 pi).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/populated_array.hpp"
#include "core/random.hpp"
#include "envmap/alias_cells.hpp"
#include "envmap/alias_table.hpp"
#include "envmap/cube.hpp"
#include "envmap/env_weighting.hpp"

namespace ibl {

struct EnvDistributionInfo {
  std::string source;            // the file it was built from, for messages and info
  std::uint64_t sourceHash = 0;  // cubeHash() of the source map
  int faceSize = 0;
  int channels = 0;  // of the source cube
  EnvWeighting weighting = EnvWeighting::Luminance;
  bool misCompensated = false;
  double totalPower = 0;        // sum of m * Omega over the sphere (uncompensated), measure x sr
  double sampledPower = 0;      // sum of the weights the table follows (== totalPower uncompensated)
  double compensationMean = 0;  // the mean subtracted (0 without compensation)
  std::string buildOptions;     // the build command's options, for info

  bool uniformFallback() const { return !(sampledPower > 0); }
  std::size_t cellCount() const { return uniformFallback() ? 0 : std::size_t(6) * faceSize * faceSize; }
};

struct EnvDistribution {
  EnvDistributionInfo info;
  AliasCells table;  // cellCount() cells (built, or mapped from the cache); empty for the uniform fallback
};

struct EnvBuildOptions {
  EnvWeighting weighting = EnvWeighting::Luminance;
  bool misCompensation = false;
  int threads = 0;
};

// The hash a distribution records: each face row's floats hashed by fnv1a64Lanes (rows in
// parallel), then FNV-1a 64 over face size, channel count and the row hashes in order.
std::uint64_t cubeHash(const CubeMap& cube);

// The target weights m_k * Omega_k (compensated if asked), in texel order, rounded to float
// (the table follows these to double precision); mean receives the subtracted mean and
// totalPower the uncompensated sum (both in double).
PopulatedArray<float> texelWeights(const CubeMap& cube, const EnvBuildOptions& options, double* mean = nullptr,
                                   double* totalPower = nullptr);

// The cube's texels must be finite and non-negative (the caller enforces latlong2cube's rule).
EnvDistribution buildEnvDistribution(const CubeMap& cube, const std::string& source, const EnvBuildOptions& options);

// One sample, as the shader returns it.
struct EnvSample {
  int face = 0, i = 0, j = 0;
  glm::vec3 direction{0.0f};
  float pdf = 0;
};

// The CPU twin of shaders/env/env_sampling.glsl's sampleEnv and pdfEnv, in the
// same float and integer arithmetic. bits = (index hi, index lo, coin hi, coin lo),
// u = the position inside the texel (or on the sphere for the fallback), each in (0, 1).
EnvSample sampleEnv(const EnvDistribution& dist, const rng::U4& bits, glm::vec2 u);
float pdfEnv(const EnvDistribution& dist, glm::vec3 direction);

// The solid-angle density inside texel `probability` at face coordinates (a, b).
float texelDensity(float probability, int faceSize, float a, float b);

}  // namespace ibl
