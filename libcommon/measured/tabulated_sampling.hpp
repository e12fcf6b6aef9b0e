#pragma once
// --measured-sampling tabulated: a sampling distribution built from the data
// (docs/measured-brdfs.md). An isotropic table depends on theta_v and on
// phi_l - phi_v only, so for each of kViewBins bins of theta_v (uniform in
// theta) the hemisphere of L is cut into kThetaBins x kPhiBins cells (uniform in
// theta_l and in phi_l - phi_v); a cell's probability is proportional to the
// integral over it of luminance(f_r) cos theta_l at the bin's central view
// (midpoint rule, kSub x kSub sub-cells). The density is bilinear in
// (cos theta_l, phi) inside each cell between node values (the mean density of
// the cells around a node), so it is continuous; a cell is picked by its mass,
// then L by inverting the bilinear density (pbrt-v4's SampleBilinear). A defensive share kCosineShare of cosine
// sampling keeps the pdf positive wherever the BRDF is (cells the quadrature saw as black):
//   pdf(L) = (1 - m) bilinear(nodes)(L) + m cos theta_l / pi.
// shaders/measured/tabulated_sampling.glsl samples and evaluates it.
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/brdf_textures.hpp"
#include "measured/merl_table.hpp"

namespace ibl::measured {

inline constexpr int kViewBins = 32, kThetaBins = 32, kPhiBins = 64, kSub = 4;
inline constexpr float kCosineShare = 0.1f;
inline constexpr int kCellsPerView = kThetaBins * kPhiBins;
inline constexpr int kNodesPerView = (kThetaBins + 1) * kPhiBins;  // phi wraps

class TabulatedSampling {
 public:
  std::uint64_t sourceHash = 0;  // of the MERL file it was built from
  std::vector<float> density;    // kViewBins rows of kNodesPerView (theta-major), normalised pdf values
  std::vector<float> cdf;        // kViewBins rows of kCellsPerView + 1 cell-mass sums (0 first, 1 last)

  std::uint64_t hash() const;
  // Adds ibl_uTabDensity and ibl_uTabCdf (R32F 2D textures, one row per view bin).
  void appendTextures(brdf::UploadedBrdfTextures& out) const;
};

TabulatedSampling buildTabulatedSampling(const MerlTable& table);

// The cache (CONVENTIONS: magic, version, hash of the source):
//   "IBLMSAMP", uint32 version, uint32 view, theta, phi bins, uint32 sub-cells,
//   float cosine share, uint64 source hash, then the node densities and the cdf (float32).
void writeTabulatedSampling(const std::string& path, const TabulatedSampling& s);
// ToolError naming the file and how to rebuild it when it does not fit `expectedSourceHash`.
TabulatedSampling readTabulatedSampling(const std::string& path, std::uint64_t expectedSourceHash,
                                        const std::string& sourceName);

// Reads the cache when it exists (and fits), else builds it and writes it there.
TabulatedSampling loadOrBuildTabulatedSampling(const MerlTable& table, const std::string& sourceName,
                                               const std::string& cachePath, bool quiet);

}  // namespace ibl::measured
