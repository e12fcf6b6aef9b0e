#pragma once
// MERL isotropic BRDF tables (Matusik et al. 2003, "A data-driven reflectance
// model"), the `.binary` layout (docs/measured-brdfs.md):
//   three little-endian int32 dimensions whose product is 90 x 90 x 180
//   (theta_h, theta_d, phi_d), then three planes (red, green, blue) of
//   90 * 90 * 180 little-endian doubles, phi_d fastest, theta_h slowest.
// Stored values times the channel scale (1/1500, 1.15/1500, 1.66/1500) are f_r in 1/sr.
// Negative entries mark missing measurements: they become 0 and are counted.
// NaN or infinite entries, a wrong header, size or a truncated file are errors.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ibl::measured {

inline constexpr int kMerlThetaH = 90, kMerlThetaD = 90, kMerlPhiD = 180;
inline constexpr std::size_t kMerlCells = std::size_t(kMerlThetaH) * kMerlThetaD * kMerlPhiD;
inline constexpr double kMerlScale[3] = {1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0};
inline constexpr std::size_t kMerlFileBytes = 12 + kMerlCells * 3 * 8;

struct MerlTable {
  std::vector<float> rgb;   // kMerlCells * 3, interleaved, scaled: f_r in 1/sr
  std::size_t missing = 0;  // entries (cell and channel) that were negative, now 0
  std::uint64_t hash = 0;   // FNV-1a of the file's bytes (caches built from it)
};

// The cell of (theta_h, theta_d, phi_d) indices, phi_d fastest.
inline std::size_t merlCell(int thetaH, int thetaD, int phiD) {
  return (std::size_t(thetaH) * kMerlThetaD + thetaD) * kMerlPhiD + phiD;
}

// The dimensions a parse expects (theta_h, theta_d, phi_d): the real table's, or,
// as a test seam, a smaller one, so the fuzz harness drives the same header, size
// and value checks with a body of a few hundred bytes instead of 35 MB.
struct MerlShape {
  int thetaH = kMerlThetaH, thetaD = kMerlThetaD, phiD = kMerlPhiD;
  std::size_t cells() const { return std::size_t(thetaH) * thetaD * phiD; }
  std::size_t fileBytes() const { return 12 + cells() * 3 * 8; }
};

// Parses a whole file's bytes; `name` is what errors call it. ToolError(name, ...) on bad input.
MerlTable parseMerlBytes(const std::string& name, std::string_view bytes);
// The same for a table of `shape` (rgb then holds shape.cells() * 3 values).
MerlTable parseMerlBytes(const std::string& name, std::string_view bytes, const MerlShape& shape);
MerlTable readMerlFile(const std::string& path);

// The file's bytes for a table of f_r values (rgb interleaved, kMerlCells * 3);
// a negative value is written as a missing entry (-1).
std::string merlBytes(const std::vector<float>& rgb);
void writeMerlFile(const std::string& path, const std::vector<float>& rgb);

}  // namespace ibl::measured
