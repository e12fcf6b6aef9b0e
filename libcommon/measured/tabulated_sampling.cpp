#include "measured/tabulated_sampling.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/atomic_output.hpp"
#include "core/checksum.hpp"
#include "core/error.hpp"
#include "core/file_bytes.hpp"
#include "core/hash.hpp"
#include "core/parallel.hpp"
#include "measured/merl_lookup.hpp"

namespace ibl::measured {

namespace {

constexpr char kMagic[8] = {'I', 'B', 'L', 'M', 'S', 'A', 'M', 'P'};
constexpr std::uint32_t kVersion = 3;  // 2: bilinear node densities; 3: the checksum
// magic, version, 4 bin counts, cosine share, source hash; then the checksum: XXH3-64 of every other byte.
constexpr std::size_t kChecksumAt = 8 + 4 * 5 + 4 + 8;
constexpr std::size_t kHeader = kChecksumAt + 8;

std::uint64_t cacheChecksum(std::string_view b) {
  return payloadChecksum({b.data(), kChecksumAt}, {b.data() + kHeader, b.size() - kHeader});
}
constexpr double kPi = 3.14159265358979323846;

gl::Texture rowsTexture(const std::vector<float>& v, int width, int height) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, t.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, v.data());
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

template <class T>
void put(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}
template <class T>
T get(std::string_view b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

double cellSolidAngle(int i) {
  const double t0 = i * kPi / 2 / kThetaBins, t1 = (i + 1) * kPi / 2 / kThetaBins;
  return (std::cos(t0) - std::cos(t1)) * 2 * kPi / kPhiBins;
}

}  // namespace

std::uint64_t TabulatedSampling::hash() const {
  return fnv1a64Floats(cdf.data(), cdf.size(), fnv1a64Floats(density.data(), density.size()));
}

void TabulatedSampling::appendTextures(brdf::UploadedBrdfTextures& out) const {
  out.textures.push_back({"ibl_uTabDensity", GL_TEXTURE_2D, rowsTexture(density, kNodesPerView, kViewBins)});
  out.textures.push_back({"ibl_uTabCdf", GL_TEXTURE_2D, rowsTexture(cdf, kCellsPerView + 1, kViewBins)});
}

TabulatedSampling buildTabulatedSampling(const MerlTable& table) {
  TabulatedSampling s;
  s.sourceHash = table.hash;
  s.density.assign(static_cast<std::size_t>(kViewBins) * kNodesPerView, 0.0f);
  s.cdf.assign(static_cast<std::size_t>(kViewBins) * (kCellsPerView + 1), 0.0f);
  parallelFor(kViewBins, 0, [&](std::size_t begin, std::size_t end) {
    std::vector<double> w(kCellsPerView);
    for (std::size_t k = begin; k < end; ++k) {
      const double tv = (k + 0.5) / kViewBins * kPi / 2;
      const std::array<float, 3> v = {static_cast<float>(std::sin(tv)), 0.0f, static_cast<float>(std::cos(tv))};
      double total = 0;
      for (int i = 0; i < kThetaBins; ++i) {
        const double t0 = i * kPi / 2 / kThetaBins, t1 = (i + 1) * kPi / 2 / kThetaBins;
        const double omega = cellSolidAngle(i);
        for (int j = 0; j < kPhiBins; ++j) {
          double sum = 0;
          for (int a = 0; a < kSub; ++a)
            for (int b = 0; b < kSub; ++b) {
              // Midpoints uniform in cos theta and phi: equal solid angle each.
              const double c = std::cos(t0) + (std::cos(t1) - std::cos(t0)) * (a + 0.5) / kSub;
              const double sn = std::sqrt(std::max(0.0, 1 - c * c));
              const double phi = (j + (b + 0.5) / kSub) * 2 * kPi / kPhiBins;
              const std::array<float, 3> l = {static_cast<float>(sn * std::cos(phi)),
                                              static_cast<float>(sn * std::sin(phi)), static_cast<float>(c)};
              const auto f = merlLookup(table, l, v);
              sum += (0.2126 * f[0] + 0.7152 * f[1] + 0.0722 * f[2]) * c;
            }
          w[i * kPhiBins + j] = sum / (kSub * kSub) * omega;
          total += w[i * kPhiBins + j];
        }
      }
      if (!(total > 0)) {  // a black row: the cosine distribution over the cells
        for (int i = 0; i < kThetaBins; ++i) {
          const double t0 = i * kPi / 2 / kThetaBins, t1 = (i + 1) * kPi / 2 / kThetaBins;
          for (int j = 0; j < kPhiBins; ++j)
            w[i * kPhiBins + j] = std::cos(t0) * std::cos(t0) - std::cos(t1) * std::cos(t1);
        }
      }
      // Node densities: the mean density of the cells around each node.
      std::vector<double> node(kNodesPerView, 0.0);
      for (int i = 0; i <= kThetaBins; ++i)
        for (int j = 0; j < kPhiBins; ++j) {
          double sum = 0;
          int n = 0;
          for (int ci : {i - 1, i})
            for (int cj : {j - 1, j}) {
              if (ci < 0 || ci >= kThetaBins) continue;
              const int c = ci * kPhiBins + (cj + kPhiBins) % kPhiBins;
              sum += w[c] / cellSolidAngle(ci);
              ++n;
            }
          node[i * kPhiBins + j] = sum / n;
        }
      // Cell masses: solid angle times the mean of the corners (exact for a
      // density bilinear in cos theta and phi); normalised to 1 with the nodes.
      std::vector<double> mass(kCellsPerView);
      double norm = 0;
      for (int i = 0; i < kThetaBins; ++i)
        for (int j = 0; j < kPhiBins; ++j) {
          const int j1 = (j + 1) % kPhiBins;
          mass[i * kPhiBins + j] = cellSolidAngle(i) * 0.25 *
                                   (node[i * kPhiBins + j] + node[i * kPhiBins + j1] + node[(i + 1) * kPhiBins + j] +
                                    node[(i + 1) * kPhiBins + j1]);
          norm += mass[i * kPhiBins + j];
        }
      float* d = &s.density[k * kNodesPerView];
      for (int n = 0; n < kNodesPerView; ++n) d[n] = static_cast<float>(node[n] / norm);
      float* c = &s.cdf[k * (kCellsPerView + 1)];
      double run = 0;
      for (int n = 0; n < kCellsPerView; ++n) {
        c[n] = static_cast<float>(run);
        run += mass[n] / norm;
      }
      c[kCellsPerView] = 1.0f;
    }
  });
  return s;
}

void writeTabulatedSampling(const std::string& path, const TabulatedSampling& s) {
  std::string b(kHeader + (s.density.size() + s.cdf.size()) * 4, '\0');
  std::memcpy(b.data(), kMagic, 8);
  put<std::uint32_t>(b, 8, kVersion);
  put<std::uint32_t>(b, 12, kViewBins);
  put<std::uint32_t>(b, 16, kThetaBins);
  put<std::uint32_t>(b, 20, kPhiBins);
  put<std::uint32_t>(b, 24, kSub);
  put<float>(b, 28, kCosineShare);
  put<std::uint64_t>(b, 32, s.sourceHash);
  std::memcpy(b.data() + kHeader, s.density.data(), s.density.size() * 4);
  std::memcpy(b.data() + kHeader + s.density.size() * 4, s.cdf.data(), s.cdf.size() * 4);
  put<std::uint64_t>(b, kChecksumAt, cacheChecksum(b));
  writeFileAtomically(path, {b}, "the tabulated sampling cache");
}

TabulatedSampling readTabulatedSampling(const std::string& path, std::uint64_t expectedSourceHash,
                                        const std::string& sourceName) {
  const FileBytes file(path, "tabulated sampling cache");
  const std::string_view b = file.view();
  const std::string hint = "; delete it and brdf-render --measured-sampling tabulated rebuilds it from " + sourceName +
                           " (`rm " + path + "`)";
  if (b.size() < 8 || std::memcmp(b.data(), kMagic, 8) != 0)
    throw ToolError(path, "is not a tabulated sampling cache (wrong magic)" + hint);
  if (b.size() < kHeader) throw ToolError(path, "truncated tabulated sampling cache" + hint);
  const auto version = get<std::uint32_t>(b, 8);
  if (version != kVersion)
    throw ToolError(path, "tabulated sampling cache of format version " + std::to_string(version) +
                              " (this build reads " + std::to_string(kVersion) + ")" + hint);
  if (get<std::uint32_t>(b, 12) != kViewBins || get<std::uint32_t>(b, 16) != kThetaBins ||
      get<std::uint32_t>(b, 20) != kPhiBins || get<std::uint32_t>(b, 24) != kSub || get<float>(b, 28) != kCosineShare)
    throw ToolError(path, "tabulated sampling cache built with other bins" + hint);
  if (b.size() == kHeader + (static_cast<std::size_t>(kViewBins) * kNodesPerView +
                             static_cast<std::size_t>(kViewBins) * (kCellsPerView + 1)) *
                                4 &&
      get<std::uint64_t>(b, kChecksumAt) != cacheChecksum(b))
    throw ToolError(path, "tabulated sampling cache is corrupt: its checksum does not match its contents" + hint);
  if (get<std::uint64_t>(b, 32) != expectedSourceHash)
    throw ToolError(path, "tabulated sampling cache built from another table than " + sourceName + hint);
  TabulatedSampling s;
  s.sourceHash = expectedSourceHash;
  s.density.resize(static_cast<std::size_t>(kViewBins) * kNodesPerView);
  s.cdf.resize(static_cast<std::size_t>(kViewBins) * (kCellsPerView + 1));
  if (b.size() != kHeader + (s.density.size() + s.cdf.size()) * 4)
    throw ToolError(path,
                    "tabulated sampling cache has the wrong size (" + std::to_string(b.size()) + " bytes)" + hint);
  std::memcpy(s.density.data(), b.data() + kHeader, s.density.size() * 4);
  std::memcpy(s.cdf.data(), b.data() + kHeader + s.density.size() * 4, s.cdf.size() * 4);
  for (float v : s.density)
    if (!std::isfinite(v) || v < 0) throw ToolError(path, "tabulated sampling cache holds a bad density" + hint);
  return s;
}

TabulatedSampling loadOrBuildTabulatedSampling(const MerlTable& table, const std::string& sourceName,
                                               const std::string& cachePath, bool quiet) {
  if (std::filesystem::exists(cachePath)) return readTabulatedSampling(cachePath, table.hash, sourceName);
  TabulatedSampling s = buildTabulatedSampling(table);
  writeTabulatedSampling(cachePath, s);
  if (!quiet) std::cerr << "note: " << sourceName << ": tabulated sampling written to " << cachePath << "\n";
  return s;
}

}  // namespace ibl::measured
static_assert(ibl::measured::kCellsPerView == 2048,
              "shaders/measured/tabulated_sampling.glsl searches 2048 cells in 11 steps");
