#pragma once
// MIT CSAIL anisotropic BRDF tables (Ngan, Durand, Matusik 2005, "Experimental
// analysis of BRDF models"), the `.dat` layout as the dataset's notes and BRDF
// Explorer describe it (docs/measured-brdfs.md):
//   16 little-endian int32: [0..3] bins of theta_in, theta_out, phi_diff, phi_in;
//   [6] parametrisation (1: standard), [7] binning (0: uniform), [9] half_data
//   (0: phi_diff over [0, 2 pi); 1: [0, pi], refused here: its fold is not
//   documented), [10] channels (3); the others reserved;
//   then three planes (red, green, blue) of float32, phi_in fastest, then
//   phi_diff, theta_out, theta_in slowest. Uniform bins: theta over [0, pi/2],
//   phi_in and phi_diff = phi_out - phi_in over [0, 2 pi).
// Values are taken as f_r in 1/sr (no scale). Negative entries are missing: 0, counted.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ibl::measured {

struct MitDims {
  int thetaIn = 45, thetaOut = 45, phiDiff = 180, phiIn = 90;  // the dataset's resolution
  std::size_t cells() const { return std::size_t(thetaIn) * thetaOut * phiDiff * phiIn; }
};
inline constexpr std::size_t kMitHeaderBytes = 64;

struct MitTable {
  MitDims dims;
  std::vector<float> rgb;  // cells * 3, interleaved, in the file's cell order
  std::size_t missing = 0;
  std::uint64_t hash = 0;
};

inline std::size_t mitCell(const MitDims& d, int thetaIn, int thetaOut, int phiDiff, int phiIn) {
  return ((std::size_t(thetaIn) * d.thetaOut + thetaOut) * d.phiDiff + phiDiff) * d.phiIn + phiIn;
}

MitDims parseMitDims(const std::string& text);  // "45,45,180,90"
MitTable parseMitBytes(const std::string& name, std::string_view bytes);
MitTable readMitFile(const std::string& path);
std::string mitBytes(const MitDims& dims, const std::vector<float>& rgb);  // negative -> -1 (missing)
void writeMitFile(const std::string& path, const MitDims& dims, const std::vector<float>& rgb);

// The CPU reference of shaders/measured/mit.glsl (float, the same steps).
// Azimuths as BRDF Explorer measures them for these files: phi = atan2(-y, -x)
// in the shading frame (x = X, y = Y, z = N).
struct MitCellIndex {
  int thetaIn, thetaOut, phiDiff, phiIn;
};
std::optional<MitCellIndex> mitCellOf(const MitDims& d, const std::array<float, 3>& l, const std::array<float, 3>& v);

}  // namespace ibl::measured
