#include "brdf/check.hpp"

#include <algorithm>
#include <cmath>

#include "brdf/check_bins.hpp"
#include "brdf/check_parameters.hpp"
#include "brdf/check_passes.hpp"
#include "brdf/check_tally.hpp"
#include "brdf/chi_square.hpp"
#include "brdf/pdf_integral.hpp"
#include "core/error.hpp"

namespace ibl::brdf {

namespace {

constexpr int kSecondInitialSplit = 7;  // the pdf integral's second node set (its first: 8x8)
constexpr int kScanSide = 1;            // the value scan's target (unused until the scan runs)

bool bad(float v) {
  return !std::isfinite(v) || v < 0;
}

// Test 1 on the eval pass: NaN, Inf or negative f (either argument order), and
// the largest reciprocity error where both are fine.
void tallyValues(const std::vector<float>& ev, CaseResult& r) {
  for (std::size_t i = 0; i < ev.size(); i += 4) {
    if (bad(ev[i]) || bad(ev[i + 1]) || bad(ev[i + 2]))
      ++r.badValues;
    else if (std::isfinite(ev[i + 3]))
      r.reciprocity = std::max(r.reciprocity, double(ev[i + 3]));
  }
}

// The pilot samples with a usable pdf (positive, finite).
std::vector<PilotPoint> pilotPoints(const std::vector<float>& pv) {
  std::vector<PilotPoint> points;
  for (std::size_t i = 0; i < pv.size(); i += 4) {
    if (!(pv[i + 3] > 0) || !std::isfinite(pv[i + 3])) continue;
    const Angles a = anglesOf(pv[i], pv[i + 1], pv[i + 2]);
    points.push_back({a.theta, a.phi, -1, pv[i + 3]});
  }
  return points;
}

std::vector<Angles> anglesOfPilot(const std::vector<PilotPoint>& pilot) {
  std::vector<Angles> a;
  for (const PilotPoint& p : pilot) a.push_back({p.theta, p.phi});
  return a;
}

// Test 2's expected counts: pdfBRDF integrated over the bins twice, on different
// nodes (8x8 and 7x7 sub-cells to start with). Where a lobe is a few float32
// steps of L wide, pdfBRDF sees its half vector only to a fraction of alpha, and
// the two integrals differ by what float32 (and the quadrature) cannot resolve:
// that spread is each bin's uncertainty in the chi-square; elsewhere both agree
// to the tolerance and nothing is loosened.
ExpectedCounts integrateExpected(const CheckPasses& passes, const CaseBinding& binding, const SphereBins& bins,
                                 const std::vector<PilotPoint>& pilot, double n, double quadratureTolerance,
                                 CaseResult& r) {
  const PdfEvaluator evaluatePdf = [&](const std::vector<FloatDirection>& dirs) { return passes.pdfAt(binding, dirs); };
  const BinOfDirection binOfDirection = [&](const FloatDirection& d) { return bins.binOf(anglesOf(d[0], d[1], d[2])); };
  const std::vector<SphereRect> rects = bins.rects();
  PdfIntegralOptions first;
  first.cellTolerance = quadratureTolerance / n;
  PdfIntegralOptions second = first;
  second.initialSplit = kSecondInitialSplit;
  const PdfIntegral a = integratePdf(rects, evaluatePdf, binOfDirection, pilot, first);
  const PdfIntegral b = integratePdf(rects, evaluatePdf, binOfDirection, pilot, second);
  r.badValues += a.badValues + b.badValues;
  r.quadraturePoints = static_cast<long>(a.points + b.points);
  r.unresolvedCells = a.unresolvedCells + b.unresolvedCells;
  return tabulateExpected(a, b, bins, n);
}

// The verdicts and the albedo from the counts.
void judgeCase(const SampleTally& t, const ChiSquareResult& chi, double n, double pThreshold, const CheckOptions& o,
               CaseResult& r) {
  r.chiSquare = chi.statistic, r.dof = chi.degreesOfFreedom, r.pValue = chi.pValue;
  r.mismatchShare = t.mismatches / n;
  r.maxMismatch = t.maxMismatch;
  for (int c = 0; c < 3; ++c) {
    const double mean = t.weightSum[c] / n, var = std::max(0.0, t.weightSumSq[c] / n - mean * mean);
    if (mean >= r.albedo) r.albedo = mean, r.albedoError = std::sqrt(var / n);
  }
  r.failValues = r.badValues > 0;
  r.failChiSquare = !(r.pValue >= pThreshold);
  r.failIntegral = !(r.pdfIntegral <= 1 + o.integralTolerance);
  r.failMismatch = r.mismatchShare > o.mismatchFraction;
  r.warnAlbedo = r.albedo - 3 * r.albedoError > 1 + 1e-3;
  r.warnReciprocity = r.reciprocity > o.reciprocityTolerance;
}

struct CaseSpec {
  const ParameterSet& set;
  double angle, phi;
  std::uint32_t seed;  // picks the pilot, the samples and the random directions
};

CaseResult runCase(const CheckPasses& passes, const CaseSpec& spec, const CheckOptions& o, double pThreshold,
                   const std::string& brdfName) {
  CaseResult r;
  r.set = spec.set.label;
  r.viewAngle = spec.angle;
  const CheckFrame frame = viewFrame(spec.angle, spec.phi);
  tallyValues(passes.evaluate({spec.set.values, frame, spec.seed}), r);

  // Pilot samples (another seed) place the bin edges.
  std::vector<PilotPoint> pilot = pilotPoints(passes.pilot({spec.set.values, frame, spec.seed + 1}));
  const SphereBins bins = pilotBins(anglesOfPilot(pilot));
  if (bins.count() > kMaxBins)
    throw ToolError("", brdfName + ": --check: too many bins (" + std::to_string(bins.count()) + ")");
  for (PilotPoint& p : pilot) p.bin = bins.binOf({p.theta, p.phi});

  const double n = static_cast<double>(o.sampleWidth) * o.sampleHeight;
  const ExpectedCounts expected =
      integrateExpected(passes, {spec.set.values, frame, spec.seed}, bins, pilot, n, o.quadratureTolerance, r);
  r.pdfIntegral = expected.largest;

  // The samples, then pdfBRDF and the albedo weight at the same directions.
  const CheckPasses::Samples s = passes.samples({spec.set.values, frame, spec.seed + 2});
  const SampleTally tally = tallySamples(s.directions, s.evaluated, bins, o.pdfTolerance);
  r.badValues += tally.badValues;
  const ChiSquareResult chi = chiSquareTest(tally.observed, expected.expected, expected.uncertainty);
  judgeCase(tally, chi, n, pThreshold, o, r);
  return r;
}

// A chi-square failure must repeat with independent samples and bins: the
// false-failure rate per case is then threshold^2, while a wrong sampler (p ~ 0)
// still fails. Other failures are deterministic and not retried.
CaseResult runCaseWithRetry(const CheckPasses& passes, const CaseSpec& spec, const CheckOptions& o, double pThreshold,
                            const std::string& brdfName) {
  CaseResult r = runCase(passes, spec, o, pThreshold, brdfName);
  if (!r.failChiSquare) return r;
  const CaseResult again =
      runCase(passes, {spec.set, spec.angle, spec.phi, spec.seed + 0x8000000u}, o, pThreshold, brdfName);
  if (!again.failChiSquare) {
    r.chiSquare = again.chiSquare, r.dof = again.dof, r.pValue = again.pValue;
    r.failChiSquare = false;
  }
  r.retried = true;
  return r;
}

}  // namespace

bool CheckReport::passed() const {
  return std::none_of(cases.begin(), cases.end(), [](const CaseResult& c) { return c.failed(); });
}

int CheckReport::warnings() const {
  return static_cast<int>(
      std::count_if(cases.begin(), cases.end(), [](const CaseResult& c) { return c.warnAlbedo || c.warnReciprocity; }));
}

CheckReport runCheck(const CompiledBrdf& brdf, const CheckOptions& o) {
  if (!brdf.provided.hasPdf())
    throw ToolError("", brdf.displayName + ":" + std::to_string(brdf.provided.sampleLine) +
                            ": --check needs pdfBRDF next to sampleBRDF");
  const CheckPasses passes(brdf, {o.evalSide, o.pilotSide, o.sampleWidth, o.sampleHeight, kScanSide, kScanSide});
  const std::vector<ParameterSet> sets = endSets(brdf.parameters);
  CheckReport report;
  report.brdf = brdf.displayName;
  report.pThreshold = sidakLevel(o.familyLevel, static_cast<int>(sets.size() * o.viewAngles.size()));
  std::uint32_t caseIndex = 0;
  for (const ParameterSet& set : sets)
    for (double angle : o.viewAngles) {
      ++caseIndex;
      const CaseSpec spec{set, angle, o.viewPhi, o.seed * 7919u + caseIndex * 4u};
      report.cases.push_back(runCaseWithRetry(passes, spec, o, report.pThreshold, brdf.displayName));
    }
  return report;
}

}  // namespace ibl::brdf
