#include "brdf/check_tally.hpp"

#include <algorithm>
#include <cmath>

#include "brdf/chi_square.hpp"

namespace ibl::brdf {

namespace {

// How far (in float32 steps of L along phi) rounding moves a sample across a bin edge.
constexpr double kEdgeSteps = 1;

bool bad(float v) {
  return !std::isfinite(v) || v < 0;
}

}  // namespace

SampleTally tallySamples(const std::vector<float>& sv, const std::vector<float>& sw, const SphereBins& bins,
                         double pdfTolerance) {
  SampleTally t;
  const int count = bins.count();
  t.observed.assign(count + 1, 0.0);
  for (std::size_t i = 0; i < sv.size(); i += 4) {
    const float pdf = sv[i + 3], pdfEval = sw[i];
    if (!std::isfinite(pdf) || pdf < 0 || bad(pdfEval) || !std::isfinite(sw[i + 1]) || !std::isfinite(sw[i + 2]) ||
        !std::isfinite(sw[i + 3])) {
      ++t.badValues;
      continue;
    }
    if (pdf == 0) {
      t.observed[count] += 1;
      continue;
    }
    ++t.sampled;
    t.observed[bins.binOf(anglesOf(sv[i], sv[i + 1], sv[i + 2]))] += 1;
    const double rel = std::abs(double(pdf) - pdfEval) / std::max(double(pdf), double(pdfEval));
    t.maxMismatch = std::max(t.maxMismatch, rel);
    if (rel > pdfTolerance) ++t.mismatches;
    for (int c = 0; c < 3; ++c)
      t.weightSum[c] += sw[i + 1 + c], t.weightSumSq[c] += double(sw[i + 1 + c]) * sw[i + 1 + c];
  }
  return t;
}

ExpectedCounts tabulateExpected(const PdfIntegral& a, const PdfIntegral& b, const SphereBins& bins, double n) {
  const int count = bins.count();
  ExpectedCounts e;
  e.expected.assign(count + 1, 0.0);
  std::vector<double> spread(count + 1);
  for (int k = 0; k < count; ++k)
    e.expected[k] = 0.5 * (a.perBin[k] + b.perBin[k]) * n, spread[k] = std::abs(a.perBin[k] - b.perBin[k]) * n;
  e.total = 0.5 * (a.total + b.total);
  e.spread = std::abs(a.total - b.total);
  e.largest = std::max(a.total, b.total);
  e.expected[count] = std::max(0.0, 1.0 - e.total) * n;
  spread[count] = e.spread * n;
  // The edge term: a bin's count times one step over its phi width, 3% for the
  // narrowest bins (32 steps), ~1e-5 for ordinary ones. Only where a lobe is a
  // few float32 steps wide does it matter.
  e.uncertainty = spread;
  for (int ring = 0; ring < bins.rings(); ++ring) {
    const double step = bins.phiStep(ring);
    for (int k = bins.ringStart[ring]; k < bins.ringStart[ring + 1]; ++k) {
      const std::size_t sector = static_cast<std::size_t>(k - bins.ringStart[ring]);
      const double width = bins.phiEdges[ring][sector + 1] - bins.phiEdges[ring][sector];
      e.uncertainty[k] = std::hypot(spread[k], e.expected[k] * kEdgeSteps * step / width);
    }
  }
  return e;
}

std::vector<BinMismatch> worstBins(const std::vector<double>& observed, const ExpectedCounts& e, const SphereBins& bins,
                                   int count) {
  const std::vector<SphereRect> rects = bins.rects();
  std::vector<BinMismatch> all;
  for (std::size_t k = 0; k < observed.size(); ++k) {
    if (e.expected[k] < kMinExpected) continue;
    const double d = observed[k] - e.expected[k], u = e.uncertainty[k];
    BinMismatch m;
    m.bin = static_cast<int>(k);
    if (k < rects.size())
      m.rect = rects[k];
    else
      m.noSample = true;
    m.observed = observed[k], m.expected = e.expected[k], m.uncertainty = u;
    m.term = d * d / (e.expected[k] + u * u);
    all.push_back(m);
  }
  std::sort(all.begin(), all.end(), [](const BinMismatch& a, const BinMismatch& b) { return a.term > b.term; });
  if (all.size() > static_cast<std::size_t>(std::max(count, 0))) all.resize(static_cast<std::size_t>(count));
  return all;
}

}  // namespace ibl::brdf
