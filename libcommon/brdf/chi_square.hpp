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
// `uncertainty[i]`, when given, is how far expected[i] itself may be off (in
// samples, one standard deviation): each cell's variance is then
// expected + uncertainty^2, so only mismatches beyond what the expected counts
// resolve count. A pool's uncertainty is the sum of its cells' (they may be off together).
ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected,
                              const std::vector<double>& uncertainty = {});

// Q(a, x), the regularised upper incomplete gamma function (Numerical Recipes 6.2 method).
double upperIncompleteGammaQ(double a, double x);

// Per-test significance keeping the family-wise level for `tests` tests (Sidak correction).
double sidakLevel(double familyLevel, int tests);

}  // namespace ibl::brdf
