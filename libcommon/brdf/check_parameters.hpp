#pragma once
// The parameter sets --check tries (no GL). Only floats with min < max and bools
// vary; colours keep their values.
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/brdf_file.hpp"

namespace ibl::brdf {

struct ParameterSet {
  std::string label;  // "defaults", "alpha=0.0001", "corner alpha=0.0001 anisotropy=0.9", ...
  std::vector<Parameter> values;
};

// Up to this many varying parameters, cornerSets gives every corner of the box.
inline constexpr int kFullCornerLimit = 4;

// The defaults (with overrides), then each float at min and max and each bool
// flipped, the others at their values.
std::vector<ParameterSet> endSets(const std::vector<Parameter>& params);

// Corners of the box (each varying float at min or max, each bool 0 or 1): all
// 2^k for k <= kFullCornerLimit; above, the rows of a strength-2 covering array
// (every two parameters meet at all four of their corners in some row, the others
// at an end too) and the all-max corner. Corners equal to an end set are kept:
// the caller dedupes against what it already ran.
std::vector<ParameterSet> cornerSets(const std::vector<Parameter>& params);

// `count` points drawn from the box's interior, seeded: uniform over each range,
// log-uniform where min > 0 and the range spans more than two decades (a Phong
// exponent from 1 to 1e6), a bool 0 or 1 with even odds.
std::vector<ParameterSet> interiorSets(const std::vector<Parameter>& params, int count, std::uint32_t seed);

// The columns of a binary covering array of strength 2 for k factors: rows[r][j]
// is factor j's level (0 or 1) in row r. Exposed for tests.
std::vector<std::vector<int>> pairCoveringRows(int k);

// A label's number: 6 significant digits.
std::string formatParameter(double v);

}  // namespace ibl::brdf
