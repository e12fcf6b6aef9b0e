#include "brdf/check_parameters.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ibl::brdf {

namespace {

bool varies(const Parameter& p) {
  return (p.type == ParamType::Float && p.min < p.max) || p.type == ParamType::Bool;
}

std::vector<std::size_t> varyingIndices(const std::vector<Parameter>& params) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (varies(params[i])) v.push_back(i);
  return v;
}

// Parameter i at its low (level 0) or high end.
float endValue(const Parameter& p, int level) {
  if (p.type == ParamType::Bool) return level ? 1.0f : 0.0f;
  return level ? p.max : p.min;
}

// A corner's set from the levels of the varying parameters.
ParameterSet cornerOf(const std::vector<Parameter>& params, const std::vector<std::size_t>& varying,
                      const std::vector<int>& levels) {
  ParameterSet s{"corner", params};
  for (std::size_t j = 0; j < varying.size(); ++j) {
    Parameter& p = s.values[varying[j]];
    p.value[0] = endValue(p, levels[j]);
    s.label += " " + p.name + "=" + formatParameter(p.value[0]);
  }
  return s;
}

// splitmix64: a fixed, portable stream (std's distributions differ between libraries).
struct SplitMix {
  std::uint64_t state;
  double next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

std::uint64_t binomial(int n, int k) {
  std::uint64_t r = 1;
  for (int i = 1; i <= k; ++i) r = r * static_cast<std::uint64_t>(n - k + i) / static_cast<std::uint64_t>(i);
  return r;
}

}  // namespace

std::string formatParameter(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::vector<ParameterSet> endSets(const std::vector<Parameter>& params) {
  std::vector<ParameterSet> sets{{"defaults", params}};
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Parameter& p = params[i];
    std::vector<float> ends;
    if (p.type == ParamType::Float) ends = {p.min, p.max};
    if (p.type == ParamType::Bool) ends = {p.value[0] != 0 ? 0.0f : 1.0f};
    for (float v : ends) {
      if (p.type == ParamType::Float && v == p.value[0]) continue;
      ParameterSet s{p.name + "=" + formatParameter(v), params};
      s.values[i].value[0] = v;
      sets.push_back(std::move(s));
    }
  }
  return sets;
}

// Columns: distinct binary words of length N with a 0 in row 0 and ceil(N/2)
// ones elsewhere. Row 0 gives (0, 0); two distinct words of equal weight each
// have a 1 where the other has a 0; two ceil(N/2)-subsets of N - 1 rows meet,
// giving (1, 1). N is the least with enough such words (6 rows for 10 factors).
std::vector<std::vector<int>> pairCoveringRows(int k) {
  int n = 2;
  while (binomial(n - 1, (n + 1) / 2) < static_cast<std::uint64_t>(std::max(k, 1))) ++n;
  const int ones = (n + 1) / 2;
  std::vector<std::vector<int>> rows(n, std::vector<int>(k, 0));
  int column = 0;
  for (std::uint32_t word = 0; column < k && word < (1u << (n - 1)); ++word) {
    if (__builtin_popcount(word) != ones) continue;
    for (int r = 1; r < n; ++r) rows[r][column] = (word >> (r - 1)) & 1;
    ++column;
  }
  return rows;
}

std::vector<ParameterSet> cornerSets(const std::vector<Parameter>& params) {
  const std::vector<std::size_t> varying = varyingIndices(params);
  const int k = static_cast<int>(varying.size());
  std::vector<ParameterSet> sets;
  if (k == 0) return sets;
  if (k <= kFullCornerLimit) {
    for (int mask = 0; mask < (1 << k); ++mask) {
      std::vector<int> levels(k);
      for (int j = 0; j < k; ++j) levels[j] = (mask >> j) & 1;
      sets.push_back(cornerOf(params, varying, levels));
    }
    return sets;
  }
  for (const std::vector<int>& row : pairCoveringRows(k)) sets.push_back(cornerOf(params, varying, row));
  sets.push_back(cornerOf(params, varying, std::vector<int>(k, 1)));
  return sets;
}

std::vector<ParameterSet> interiorSets(const std::vector<Parameter>& params, int count, std::uint32_t seed) {
  const std::vector<std::size_t> varying = varyingIndices(params);
  std::vector<ParameterSet> sets;
  if (varying.empty()) return sets;
  SplitMix random{0x5eed0000ull + seed};
  for (int n = 0; n < count; ++n) {
    ParameterSet s{"interior", params};
    for (std::size_t i : varying) {
      Parameter& p = s.values[i];
      const double u = random.next();
      if (p.type == ParamType::Bool)
        p.value[0] = u < 0.5 ? 0.0f : 1.0f;
      else if (p.min > 0 && p.max > 100 * p.min)
        p.value[0] = static_cast<float>(p.min * std::pow(double(p.max) / p.min, u));
      else
        p.value[0] = static_cast<float>(p.min + (double(p.max) - p.min) * u);
      if (p.type == ParamType::Float) p.value[0] = std::fmin(std::fmax(p.value[0], p.min), p.max);
      s.label += " " + p.name + "=" + formatParameter(p.value[0]);
    }
    sets.push_back(std::move(s));
  }
  return sets;
}

}  // namespace ibl::brdf
