#include "measured/merl_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/file_bytes.hpp"
#include "core/hash.hpp"

namespace ibl::measured {

namespace {

// The format is little-endian; so is every machine this project builds on.
static_assert(sizeof(double) == 8 && sizeof(std::int32_t) == 4);

std::int32_t int32At(std::string_view b, std::size_t offset) {
  std::int32_t v;
  std::memcpy(&v, b.data() + offset, 4);
  return v;
}

}  // namespace

MerlTable parseMerlBytes(const std::string& name, std::string_view bytes) {
  return parseMerlBytes(name, bytes, MerlShape{});
}

MerlTable parseMerlBytes(const std::string& name, std::string_view bytes, const MerlShape& shape) {
  if (bytes.size() < 12)
    throw ToolError(
        name, "not a MERL .binary file: " + std::to_string(bytes.size()) + " bytes, shorter than its 12-byte header");
  const std::int64_t d0 = int32At(bytes, 0), d1 = int32At(bytes, 4), d2 = int32At(bytes, 8);
  // Each factor at most the cell count, so the product fits in 64 bits.
  const std::size_t cellCount = shape.cells(), fileBytes = shape.fileBytes();
  const auto cells = static_cast<std::int64_t>(cellCount);
  if (d0 <= 0 || d1 <= 0 || d2 <= 0 || d0 > cells || d1 > cells || d2 > cells || d0 * d1 * d2 != cells)
    throw ToolError(name, "not a MERL .binary file: header dimensions " + std::to_string(d0) + " x " +
                              std::to_string(d1) + " x " + std::to_string(d2) + ", expected a product of " +
                              std::to_string(shape.thetaH) + " x " + std::to_string(shape.thetaD) + " x " +
                              std::to_string(shape.phiD) + " = " + std::to_string(cellCount));
  if (bytes.size() < fileBytes)
    throw ToolError(
        name, "truncated MERL file: " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(fileBytes));
  if (bytes.size() > fileBytes)
    throw ToolError(name, "wrong size for a MERL file: " + std::to_string(bytes.size() - fileBytes) +
                              " bytes after the table (expected " + std::to_string(fileBytes) + " in all)");
  MerlTable t;
  t.rgb.resize(cellCount * 3);
  const char* data = bytes.data() + 12;
  const std::size_t perThetaH = std::size_t(shape.thetaD) * shape.phiD;
  for (int c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < cellCount; ++k) {
      double v;
      std::memcpy(&v, data + (c * cellCount + k) * 8, 8);
      const auto where = [&] {
        return std::string(c == 0   ? "red"
                           : c == 1 ? "green"
                                    : "blue") +
               " plane at cell " + std::to_string(k) + " (theta_h " + std::to_string(k / perThetaH) + ", theta_d " +
               std::to_string(k / shape.phiD % shape.thetaD) + ", phi_d " + std::to_string(k % shape.phiD) + ")";
      };
      if (!std::isfinite(v))
        throw ToolError(name, std::string(std::isnan(v) ? "NaN" : "infinite") + " entry in the " + where());
      // The table is float: a finite double beyond its range would become infinite there.
      if (v * kMerlScale[c] > std::numeric_limits<float>::max()) {
        std::ostringstream value;
        value << v;
        throw ToolError(name, "entry " + value.str() + " in the " + where() + " is beyond float range");
      }
      if (v < 0) {
        ++t.missing;
        v = 0;
      }
      t.rgb[k * 3 + c] = static_cast<float>(v * kMerlScale[c]);
    }
  }
  t.hash = fnv1a64WordBytes(bytes.data(), bytes.size());  // the size is a multiple of 4 (checked)
  return t;
}

MerlTable readMerlFile(const std::string& path) {
  const FileBytes bytes(path, "MERL file");
  return parseMerlBytes(path, bytes.view());
}

std::string merlBytes(const std::vector<float>& rgb) {
  if (rgb.size() != kMerlCells * 3) throw ToolError("", "merlBytes: the table must have 90 x 90 x 180 x 3 values");
  std::string b(kMerlFileBytes, '\0');
  const std::int32_t dims[3] = {kMerlThetaH, kMerlThetaD, kMerlPhiD};
  std::memcpy(b.data(), dims, 12);
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < kMerlCells; ++k) {
      const float f = rgb[k * 3 + c];
      const double v = f < 0 ? -1.0 : f / kMerlScale[c];
      std::memcpy(b.data() + 12 + (c * kMerlCells + k) * 8, &v, 8);
    }
  return b;
}

void writeMerlFile(const std::string& path, const std::vector<float>& rgb) {
  const std::string b = merlBytes(rgb);
  writeFileAtomically(path, {b}, "the MERL file");
}

}  // namespace ibl::measured
