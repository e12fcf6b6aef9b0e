// --check's pure pieces, without GL: the bins from a pilot sample, the sample
// histogram, the expected counts, the worst-bin report and the parameter sets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "brdf/check_bins.hpp"
#include "brdf/check_parameters.hpp"
#include "brdf/check_tally.hpp"
#include "brdf/chi_square.hpp"

using namespace ibl::brdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

double solidAngle(const SphereRect& r) {
  return (std::cos(r.theta0) - std::cos(r.theta1)) * (r.phi1 - r.phi0);
}

// Cosine-distributed angles (a Lambert sampler's), or a narrow cap around theta0.
std::vector<Angles> pilotAngles(int count, double capWidth = 0, double theta0 = 0) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Angles> a;
  for (int i = 0; i < count; ++i) {
    const double phi = -kPi + 2 * kPi * u(rng);
    a.push_back({capWidth > 0 ? theta0 + capWidth * (u(rng) - 0.5) : std::asin(std::sqrt(u(rng))), phi});
  }
  return a;
}

Parameter floatParam(const std::string& name, float lo, float hi, float value) {
  Parameter p;
  p.name = name, p.min = lo, p.max = hi, p.value = {value, 0, 0}, p.defaults = p.value;
  return p;
}

}  // namespace

TEST(BrdfCheckPieces, PilotBinsCoverTheSphereOnceWithTheHorizonAnEdge) {
  const SphereBins bins = pilotBins(pilotAngles(16384));
  ASSERT_GT(bins.count(), 16);
  ASSERT_LE(bins.count(), kMaxBins);
  double total = 0;
  const std::vector<SphereRect> rects = bins.rects();
  ASSERT_EQ(static_cast<int>(rects.size()), bins.count());
  for (std::size_t k = 0; k < rects.size(); ++k) {
    total += solidAngle(rects[k]);
    const Angles mid{0.5 * (rects[k].theta0 + rects[k].theta1), 0.5 * (rects[k].phi0 + rects[k].phi1)};
    EXPECT_EQ(bins.binOf(mid), static_cast<int>(k));
  }
  EXPECT_NEAR(total, 4 * kPi, 1e-9);
  EXPECT_NE(std::find(bins.thetaEdges.begin(), bins.thetaEdges.end(), kPi / 2), bins.thetaEdges.end());
  // Neighbouring rings differ in width by at most 3x (the finest ratio fits the budget).
  for (std::size_t i = 1; i + 1 < bins.thetaEdges.size(); ++i) {
    const double a = bins.thetaEdges[i] - bins.thetaEdges[i - 1], b = bins.thetaEdges[i + 1] - bins.thetaEdges[i];
    EXPECT_LE(std::max(a, b) / std::min(a, b), 3.0 * 1.001) << i;
  }
}

TEST(BrdfCheckPieces, ANarrowPilotGetsNarrowBinsButNoneBelowTheFloatResolution) {
  const double theta0 = 1.0, width = 1e-3;
  const SphereBins bins = pilotBins(pilotAngles(16384, width, theta0));
  const int ring = static_cast<int>(std::upper_bound(bins.thetaEdges.begin(), bins.thetaEdges.end(), theta0) -
                                    bins.thetaEdges.begin()) -
                   1;
  const double ringWidth = bins.thetaEdges[ring + 1] - bins.thetaEdges[ring];
  EXPECT_LT(ringWidth, width);  // the lobe is cut into several rings
  for (std::size_t i = 0; i + 1 < bins.thetaEdges.size(); ++i)
    EXPECT_GE(bins.thetaEdges[i + 1] - bins.thetaEdges[i], 4 * thetaResolution(bins.thetaEdges[i]) * 0.999);
}

TEST(BrdfCheckPieces, TallyCountsSamplesNoSamplesBadValuesAndMismatches) {
  const SphereBins bins = pilotBins(pilotAngles(16384));
  // (L, pdf) and (pdfBRDF, weight rgb) for four samples.
  const float c = std::cos(0.3f), s = std::sin(0.3f);
  const std::vector<float> directions = {s, 0, c, 0.5f, s, 0, c, 0.0f, s, 0, c, NAN, s, 0, c, 0.5f};
  const std::vector<float> evaluated = {0.5f, 1, 1, 1, 0, 0, 0, 0, 0.5f, 1, 1, 1, 0.6f, 2, 2, 2};
  const SampleTally t = tallySamples(directions, evaluated, bins, 1e-2);
  EXPECT_EQ(t.badValues, 1);
  EXPECT_EQ(t.sampled, 2);
  EXPECT_EQ(t.observed.back(), 1.0);  // the pdf-0 sample
  EXPECT_EQ(t.observed[bins.binOf(anglesOf(s, 0, c))], 2.0);
  EXPECT_EQ(t.mismatches, 1);  // 0.5 against 0.6
  EXPECT_NEAR(t.maxMismatch, 0.1 / 0.6, 1e-6);
  EXPECT_DOUBLE_EQ(t.weightSum[0], 3.0);
  EXPECT_DOUBLE_EQ(t.weightSumSq[1], 5.0);
}

TEST(BrdfCheckPieces, ExpectedCountsAreTheMeanIntegralWithTheSpreadAsUncertainty) {
  const SphereBins bins = pilotBins(pilotAngles(16384));
  const int n = bins.count();
  PdfIntegral a, b;
  a.perBin.assign(n, 0.9 / n), b.perBin.assign(n, 0.9 / n);
  b.perBin[3] += 1e-4;
  a.total = 0.9, b.total = 0.9 + 1e-4;
  const double samples = 1e5;
  const ExpectedCounts e = tabulateExpected(a, b, bins, samples);
  ASSERT_EQ(static_cast<int>(e.expected.size()), n + 1);
  EXPECT_NEAR(e.expected[0], 0.9 / n * samples, 1e-9);
  EXPECT_NEAR(e.expected[3], (0.9 / n + 0.5e-4) * samples, 1e-9);
  EXPECT_NEAR(e.expected[n], (1 - 0.9 - 0.5e-4) * samples, 1e-6);
  EXPECT_NEAR(e.uncertainty[n], 1e-4 * samples, 1e-6);
  EXPECT_GE(e.uncertainty[3], 1e-4 * samples * 0.999);
  EXPECT_LT(e.uncertainty[0], 1e-3 * e.expected[0]);  // the edge term alone: tiny for ordinary bins
  EXPECT_DOUBLE_EQ(e.largest, 0.9 + 1e-4);
}

TEST(BrdfCheckPieces, WorstBinsNameTheBinThatDisagrees) {
  const SphereBins bins = pilotBins(pilotAngles(16384));
  const int n = bins.count();
  ExpectedCounts e;
  e.expected.assign(n + 1, 100.0), e.uncertainty.assign(n + 1, 0.0);
  e.expected[n] = 1.0;  // under kMinExpected: pooled, never reported
  std::vector<double> observed(e.expected);
  observed[5] = 160, observed[9] = 130, observed[n] = 50;
  const std::vector<BinMismatch> worst = worstBins(observed, e, bins, 2);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].bin, 5);
  EXPECT_NEAR(worst[0].term, 36.0, 1e-12);
  EXPECT_EQ(worst[1].bin, 9);
  EXPECT_DOUBLE_EQ(worst[0].rect.theta0, bins.rects()[5].theta0);
}

TEST(BrdfCheckPieces, EndSetsMoveOneParameterAtATime) {
  const std::vector<Parameter> p = {floatParam("alpha", 0.1f, 1, 0.3f), floatParam("k", 0, 1, 1)};
  const std::vector<ParameterSet> sets = endSets(p);
  std::vector<std::string> labels;
  for (const auto& s : sets) labels.push_back(s.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"defaults", "alpha=0.1", "alpha=1", "k=0"}));
}

TEST(BrdfCheckPieces, CornersAreEveryCornerUpToFourParameters) {
  std::vector<Parameter> p = {floatParam("a", 0, 1, 0.5f), floatParam("b", 2, 3, 2.5f), floatParam("fixed", 1, 1, 1)};
  const std::vector<ParameterSet> corners = cornerSets(p);
  ASSERT_EQ(corners.size(), 4u);
  std::set<std::pair<float, float>> seen;
  for (const auto& s : corners) {
    seen.insert({s.values[0].value[0], s.values[1].value[0]});
    EXPECT_EQ(s.values[2].value[0], 1.0f);
  }
  EXPECT_EQ(seen, (std::set<std::pair<float, float>>{{0, 2}, {0, 3}, {1, 2}, {1, 3}}));
  for (int k = 1; k <= 4; ++k) {
    std::vector<Parameter> q;
    for (int i = 0; i < k; ++i) q.push_back(floatParam("p" + std::to_string(i), 0, 1, 0.5f));
    EXPECT_EQ(cornerSets(q).size(), std::size_t(1) << k);
  }
}

TEST(BrdfCheckPieces, AboveFourParametersEveryPairMeetsAtAllFourCorners) {
  for (int k : {5, 10, 15, 20}) {
    const auto rows = pairCoveringRows(k);
    EXPECT_LE(rows.size(), 8u) << k;
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) {
        std::set<std::pair<int, int>> seen;
        for (const auto& r : rows) seen.insert({r[i], r[j]});
        EXPECT_EQ(seen.size(), 4u) << k << " " << i << " " << j;
      }
  }
  std::vector<Parameter> p;
  for (int i = 0; i < 10; ++i) p.push_back(floatParam("p" + std::to_string(i), 0, 1, 0.5f));
  EXPECT_EQ(cornerSets(p).size(), pairCoveringRows(10).size() + 1);  // and the all-max corner
}

TEST(BrdfCheckPieces, InteriorPointsAreSeededInsideTheBoxAndLogUniformOverDecades) {
  const std::vector<Parameter> p = {floatParam("n", 1, 1e6f, 100), floatParam("k", 0, 1, 0.5f)};
  const auto a = interiorSets(p, 200, 1), b = interiorSets(p, 200, 1), c = interiorSets(p, 200, 2);
  ASSERT_EQ(a.size(), 200u);
  int below1e3 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].label, b[i].label);
    for (int j = 0; j < 2; ++j) {
      EXPECT_GE(a[i].values[j].value[0], p[j].min);
      EXPECT_LE(a[i].values[j].value[0], p[j].max);
    }
    below1e3 += a[i].values[0].value[0] < 1e3f;
  }
  EXPECT_NE(a[0].label, c[0].label);
  EXPECT_GT(below1e3, 70);  // half the decades: ~100 of 200 (uniform would give ~0)
  EXPECT_LT(below1e3, 130);
}
