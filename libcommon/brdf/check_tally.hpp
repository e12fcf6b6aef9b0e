#pragma once
// --check's counts (no GL), as in Mitsuba 3's ChiSquareTest: the histogram of
// sampleBRDF's directions over the bins, the expected counts tabulated from the
// pdf integral, and the bins that disagree most (for a failing case's report).
#include <vector>

#include "brdf/check_bins.hpp"
#include "brdf/pdf_integral.hpp"

namespace ibl::brdf {

// What the sample pass read back, two RGBA floats per sample: (L, pdf returned
// by sampleBRDF) and (pdfBRDF(L), f(L) cos / pdf).
struct SampleTally {
  std::vector<double> observed;  // per bin, then one cell for "no sample" (pdf 0)
  long badValues = 0;            // NaN, Inf or negative pdf, pdfBRDF or weight
  long mismatches = 0;           // relative |pdf - pdfBRDF| over the tolerance
  double maxMismatch = 0;
  long sampled = 0;                 // samples with pdf > 0
  double weightSum[3] = {0, 0, 0};  // f cos / pdf, per channel
  double weightSumSq[3] = {0, 0, 0};
};
SampleTally tallySamples(const std::vector<float>& directions, const std::vector<float>& evaluated,
                         const SphereBins& bins, double pdfTolerance);

// Expected counts of n samples per bin (then "no sample") from two integrals of
// pdfBRDF on different nodes, with each bin's uncertainty: the two integrals'
// spread and the samples within one float32 step of a phi edge (whose side of
// it rounding decides), combined in quadrature.
struct ExpectedCounts {
  std::vector<double> expected, uncertainty;  // bins + 1
  double total = 0;                           // mean of the two integrals over the sphere
  double spread = 0;                          // |difference| of the two totals
  double largest = 0;                         // the larger total
};
ExpectedCounts tabulateExpected(const PdfIntegral& a, const PdfIntegral& b, const SphereBins& bins, double n);

// A bin's share of the chi-square: (O - E)^2 / (E + U^2); bin == count() is "no sample".
struct BinMismatch {
  int bin = -1;
  bool noSample = false;  // the "no sample" cell (no rect)
  SphereRect rect{0, 0, 0, 0};
  double observed = 0, expected = 0, uncertainty = 0, term = 0;
};
// The `count` bins with the largest terms among those expecting at least
// kMinExpected (the pooled rest has no term of its own), largest first.
std::vector<BinMismatch> worstBins(const std::vector<double>& observed, const ExpectedCounts& expected,
                                   const SphereBins& bins, int count);

}  // namespace ibl::brdf
