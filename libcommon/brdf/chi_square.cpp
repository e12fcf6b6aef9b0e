#include "brdf/chi_square.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ibl::brdf {

double upperIncompleteGammaQ(double a, double x) {
  if (x <= 0) return 1.0;
  const double lnPrefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1) {  // series for P, then Q = 1 - P
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000 && std::abs(term) > std::abs(sum) * 1e-15; ++n) sum += term *= x / (a + n);
    return std::clamp(1.0 - sum * std::exp(lnPrefix), 0.0, 1.0);
  }
  // Continued fraction for Q (modified Lentz).
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return std::clamp(std::exp(lnPrefix) * h, 0.0, 1.0);
}

double sidakLevel(double familyLevel, int tests) {
  return 1.0 - std::pow(1.0 - familyLevel, 1.0 / std::max(tests, 1));
}

ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected,
                              const std::vector<double>& uncertainty) {
  const auto u = [&](std::size_t i) { return i < uncertainty.size() ? uncertainty[i] : 0.0; };
  std::vector<std::size_t> order(expected.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return expected[a] < expected[b]; });
  ChiSquareResult r;
  // Every cell expecting fewer than kMinExpected goes into one pool; while the pool
  // itself is under it, the smallest regular cell joins it.
  double pooledO = 0, pooledE = 0, pooledU = 0;
  std::size_t first = 0;
  for (; first < order.size(); ++first) {
    if (expected[order[first]] >= kMinExpected && (first == 0 || pooledE >= kMinExpected)) break;
    pooledO += observed[order[first]], pooledE += expected[order[first]], pooledU += u(order[first]);
  }
  for (std::size_t i = first; i < order.size(); ++i) {
    const double o = observed[order[i]], e = expected[order[i]];
    r.statistic += (o - e) * (o - e) / (e + u(order[i]) * u(order[i]));
    ++r.cells;
  }
  if (pooledE > 0 || pooledO > 0) {
    // A pool still under kMinExpected (all cells tiny) is kept: samples where the pdf says none must fail.
    const double e = std::max(pooledE, 1e-12);
    r.statistic += (pooledO - e) * (pooledO - e) / (e + pooledU * pooledU);
    ++r.cells;
  }
  r.degreesOfFreedom = std::max(r.cells - 1, 1);
  r.pValue = upperIncompleteGammaQ(0.5 * r.degreesOfFreedom, 0.5 * r.statistic);
  return r;
}

}  // namespace ibl::brdf
