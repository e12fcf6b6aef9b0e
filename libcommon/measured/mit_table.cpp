#include "measured/mit_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/file_bytes.hpp"
#include "core/hash.hpp"

namespace ibl::measured {

namespace {
constexpr float kPiF = 3.14159265358979323846f;

int clampIndex(float x, int n) {
  return std::clamp(static_cast<int>(x), 0, n - 1);
}
float wrap2Pi(float a) {
  return a < 0.0f ? a + 2.0f * kPiF : a;
}
}  // namespace

MitDims parseMitDims(const std::string& text) {
  MitDims d;
  int* f[4] = {&d.thetaIn, &d.thetaOut, &d.phiDiff, &d.phiIn};
  std::size_t at = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t end = text.find(',', at);
    const std::string part = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    char* stop = nullptr;
    const long v = std::strtol(part.c_str(), &stop, 10);
    if (part.empty() || *stop != '\0' || v < 1 || v > 4096 || (k < 3) != (end != std::string::npos))
      throw ToolError(
          "", "--mit-dims: expected four positive bin counts theta_in,theta_out,phi_diff,phi_in, got '" + text + "'",
          kExitUsage);
    *f[k] = static_cast<int>(v);
    at = end + 1;
  }
  return d;
}

MitTable parseMitBytes(const std::string& name, std::string_view bytes) {
  if (bytes.size() < kMitHeaderBytes)
    throw ToolError(name, "not an MIT anisotropic .dat file: " + std::to_string(bytes.size()) +
                              " bytes, shorter than its 64-byte header");
  std::int32_t h[16];
  std::memcpy(h, bytes.data(), sizeof h);
  for (int k = 0; k < 4; ++k)
    if (h[k] <= 0 || h[k] > 4096)
      throw ToolError(name, "not an MIT anisotropic .dat file: bin count " + std::to_string(h[k]) +
                                " in header field " + std::to_string(k));
  if (h[6] != 1)
    throw ToolError(name, "MIT .dat parametrisation " + std::to_string(h[6]) + " (only 1, standard, exists)");
  if (h[7] != 0) throw ToolError(name, "MIT .dat binning " + std::to_string(h[7]) + " (only 0, uniform, exists)");
  if (h[9] != 0)
    throw ToolError(name, "MIT .dat half_data " + std::to_string(h[9]) +
                              ": only full phi_diff ranges (half_data 0) are read; the fold of half_data 1 is "
                              "not documented");
  if (h[10] != 3) throw ToolError(name, "MIT .dat with " + std::to_string(h[10]) + " channels (expected 3)");
  MitTable t;
  t.dims = {h[0], h[1], h[2], h[3]};
  const std::size_t cells = t.dims.cells(), expected = kMitHeaderBytes + cells * 3 * 4;
  if (bytes.size() < expected)
    throw ToolError(name, "truncated MIT .dat file: " + std::to_string(bytes.size()) + " bytes, expected " +
                              std::to_string(expected) + " for " + std::to_string(h[0]) + " x " + std::to_string(h[1]) +
                              " x " + std::to_string(h[2]) + " x " + std::to_string(h[3]) + " bins");
  if (bytes.size() > expected)
    throw ToolError(
        name, "wrong size for an MIT .dat file: " + std::to_string(bytes.size() - expected) + " bytes after the table");
  t.rgb.resize(cells * 3);
  const char* data = bytes.data() + kMitHeaderBytes;
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < cells; ++k) {
      float v;
      std::memcpy(&v, data + (c * cells + k) * 4, 4);
      if (!std::isfinite(v))
        throw ToolError(name, std::string(std::isnan(v) ? "NaN" : "infinite") + " entry in the " +
                                  (c == 0   ? "red"
                                   : c == 1 ? "green"
                                            : "blue") +
                                  " plane at cell " + std::to_string(k));
      if (v < 0) ++t.missing, v = 0;
      t.rgb[k * 3 + c] = v;
    }
  t.hash = fnv1a64WordBytes(bytes.data(), bytes.size());  // the size is a multiple of 4 (checked)
  return t;
}

MitTable readMitFile(const std::string& path) {
  const FileBytes bytes(path, "MIT .dat file");
  return parseMitBytes(path, bytes.view());
}

std::string mitBytes(const MitDims& d, const std::vector<float>& rgb) {
  const std::size_t cells = d.cells();
  if (rgb.size() != cells * 3) throw ToolError("", "mitBytes: the table does not match its dimensions");
  std::string b(kMitHeaderBytes + cells * 12, '\0');
  std::int32_t h[16] = {d.thetaIn, d.thetaOut, d.phiDiff, d.phiIn, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 0, 0};
  std::memcpy(b.data(), h, sizeof h);
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < cells; ++k) {
      const float v = rgb[k * 3 + c] < 0 ? -1.0f : rgb[k * 3 + c];
      std::memcpy(b.data() + kMitHeaderBytes + (c * cells + k) * 4, &v, 4);
    }
  return b;
}

void writeMitFile(const std::string& path, const MitDims& dims, const std::vector<float>& rgb) {
  const std::string b = mitBytes(dims, rgb);
  writeFileAtomically(path, {b}, "the MIT .dat file");
}

std::optional<MitCellIndex> mitCellOf(const MitDims& d, const std::array<float, 3>& l, const std::array<float, 3>& v) {
  if (l[2] < 0.0f || v[2] < 0.0f) return std::nullopt;
  const float thetaIn = std::acos(std::clamp(l[2], 0.0f, 1.0f)), thetaOut = std::acos(std::clamp(v[2], 0.0f, 1.0f));
  const float phiIn = std::atan2(-l[1], -l[0]), phiOut = std::atan2(-v[1], -v[0]);
  const float phiDiff = wrap2Pi(phiOut - phiIn);
  MitCellIndex c;
  c.thetaIn = clampIndex(thetaIn * d.thetaIn * 2.0f / kPiF, d.thetaIn);
  c.thetaOut = clampIndex(thetaOut * d.thetaOut * 2.0f / kPiF, d.thetaOut);
  c.phiDiff = clampIndex(phiDiff * d.phiDiff / (2.0f * kPiF), d.phiDiff);
  c.phiIn = clampIndex(wrap2Pi(phiIn) * d.phiIn / (2.0f * kPiF), d.phiIn);
  return c;
}

}  // namespace ibl::measured
