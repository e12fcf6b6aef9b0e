// The chi-square statistics used by brdf-compile --check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brdf/chi_square.hpp"

using namespace ibl::brdf;

TEST(BrdfChiSquare, IncompleteGammaMatchesKnownValues) {
  // Q(k/2, x/2) is the chi-square survival function: k = 2 gives exp(-x/2).
  EXPECT_NEAR(upperIncompleteGammaQ(1.0, 1.5), std::exp(-1.5), 1e-12);
  EXPECT_NEAR(upperIncompleteGammaQ(1.0, 30.0), std::exp(-30.0), 1e-20);
  // k = 1: erfc(sqrt(x/2)).
  EXPECT_NEAR(upperIncompleteGammaQ(0.5, 2.0), std::erfc(std::sqrt(2.0)), 1e-12);
  // chi-square 10 dof, x = 18.307: p = 0.05 (tables).
  EXPECT_NEAR(upperIncompleteGammaQ(5.0, 18.307 / 2), 0.05, 1e-4);
}

TEST(BrdfChiSquare, AcceptsMultinomialSamplesAndRejectsAScaledPdf) {
  std::mt19937 rng(7);
  std::vector<double> p = {0.4, 0.3, 0.2, 0.05, 0.03, 0.015, 0.004, 0.001};
  std::discrete_distribution<int> d(p.begin(), p.end());
  const int n = 20000;
  std::vector<double> observed(p.size(), 0), expected(p.size());
  for (int i = 0; i < n; ++i) observed[d(rng)] += 1;
  for (std::size_t i = 0; i < p.size(); ++i) expected[i] = p[i] * n;
  EXPECT_GT(chiSquareTest(observed, expected).pValue, 0.001);
  std::vector<double> skewed = expected;
  skewed[0] *= 1.05, skewed[1] *= 0.95;
  EXPECT_LT(chiSquareTest(observed, skewed).pValue, 1e-6);
}

TEST(BrdfChiSquare, PoolsLowExpectationCells) {
  // Ten cells expecting 1 each are pooled into one: observed 10 there is fine...
  std::vector<double> o(12, 1.0), e(12, 1.0);
  o[10] = e[10] = 500, o[11] = e[11] = 500;
  const ChiSquareResult r = chiSquareTest(o, e);
  EXPECT_EQ(r.cells, 3);
  EXPECT_NEAR(r.pValue, 1.0, 1e-9);
  // ...but samples where the pdf expects none fail.
  o[0] = 50;
  EXPECT_LT(chiSquareTest(o, e).pValue, 1e-6);
}

TEST(BrdfChiSquare, SidakLevel) {
  EXPECT_NEAR(sidakLevel(0.01, 1), 0.01, 1e-15);
  EXPECT_NEAR(1 - std::pow(1 - sidakLevel(0.01, 30), 30), 0.01, 1e-12);
}

TEST(BrdfChiSquare, AnExpectedCountsUncertaintyWidensOnlyItsCells) {
  // Two cells of 40000 expected, observed 3% apart (what float32 rounding at a
  // lobe's edges does): fails as counts alone, passes when each expected count
  // is uncertain by 3%, and a 10% error still fails with that uncertainty.
  const std::vector<double> e = {40000, 40000, 20000};
  const std::vector<double> o = {41200, 38800, 20000};
  EXPECT_LT(chiSquareTest(o, e).pValue, 1e-6);
  const std::vector<double> u = {1200, 1200, 0};
  EXPECT_GT(chiSquareTest(o, e, u).pValue, 0.1);
  const std::vector<double> far = {44000, 36000, 20000};
  EXPECT_LT(chiSquareTest(far, e, u).pValue, 1e-4);
  // An uncertainty on another cell changes nothing here.
  EXPECT_LT(chiSquareTest(o, e, {0, 0, 1200}).pValue, 1e-6);
  // A pool's uncertainty is the sum of its cells': five cells expecting 1 with 10 observed each.
  std::vector<double> po(5, 10.0), pe(5, 1.0), pu(5, 4.0);
  po.push_back(145), pe.push_back(145), pu.push_back(0);
  EXPECT_LT(chiSquareTest(po, pe).pValue, 1e-6);
  EXPECT_GT(chiSquareTest(po, pe, pu).pValue, 1e-3);
}
