#pragma once
// Pearson's chi-square goodness-of-fit test on binned counts, as in Mitsuba's
// chi2 test: cells expecting fewer than kMinExpected samples are pooled.
#include <vector>

namespace ibl::brdf {

inline constexpr double kMinExpected = 5.0;

struct ChiSquareResult {
  double statistic = 0;
  int degreesOfFreedom = 0;
  double pValue = 1;
  int cells = 0;  // after pooling
};

// observed[i] against expected[i] (same total, or the caller adds a remainder cell).
ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected);

// Q(a, x), the regularised upper incomplete gamma function (Numerical Recipes 6.2 method).
double upperIncompleteGammaQ(double a, double x);

// Per-test significance keeping the family-wise level for `tests` tests (Sidak correction).
double sidakLevel(double familyLevel, int tests);

}  // namespace ibl::brdf
