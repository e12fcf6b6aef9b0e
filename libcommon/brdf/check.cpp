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
// The mass test's floors on the integral's uncertainty. Where the sampler returns
// fewer samples than the integral says (a pdf too high), 1e-4: the quadrature
// never adds mass, and rounding costs a sample here and there. Where it returns
// more (a pdf too low, or a lobe the quadrature missed), 3e-3 of the integral:
// on lobes a few float32 steps wide both integrals miss the same sliver (3e-4 of
// GGX alpha 1e-4 at normal view) and on long thin ones up to 0.6% (Ward 1e-3 x
// 0.5 at 30 degrees, seen as z = 2), which their spread does not show; a pdf
// 1.5% low is still 4.6 standard deviations off (two draws, half the mass).
constexpr double kMassFloorHigh = 1e-4, kMassFloorLow = 3e-3;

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
  r.failMass = !(r.massP >= pThreshold);
  r.failIntegral = !(r.pdfIntegral <= 1 + r.integralTolerance);
  r.failMismatch = r.mismatchShare > o.mismatchFraction;
  r.warnAlbedo = r.albedo - 3 * r.albedoError > 1 + 1e-3;
  r.warnReciprocity = r.reciprocity > o.reciprocityTolerance;
}

struct CaseSpec {
  const ParameterSet& set;
  double angle, phi;
  std::uint32_t seed;  // picks the pilot, the samples and the random directions
};

// The mass test: of `draws` samples, `sampled` had pdf > 0; pdfBRDF's integral
// says a share `expected` should, known to `spread`. Binomial variance plus the
// integral's, as a one-degree-of-freedom chi-square. Where the integral exceeds 1
// the sampler cannot match it: that is the integral test's to judge, so the
// share is compared with min(expected, 1).
double massPValue(long sampled, long draws, double expected, double spread) {
  const double n = static_cast<double>(draws), e = std::clamp(expected, 0.0, 1.0);
  const double d = static_cast<double>(sampled) - n * e;
  const double floor = d < 0 ? kMassFloorHigh : kMassFloorLow * e;
  const double u = std::max(spread, floor) * n;
  const double var = n * e * (1 - e) + u * u;
  return upperIncompleteGammaQ(0.5, 0.5 * d * d / var);
}

// The extra draws of the mass test count only what the sampler returned.
void countMassDraws(const CheckPasses& passes, const CaseSpec& spec, const CheckFrame& frame, int draws, long& sampled,
                    long& total) {
  for (int k = 1; k < draws; ++k) {
    const std::vector<float> sv =
        passes.sampledDirections({spec.set.values, frame, spec.seed + 3 + (k - 1) * 0x1000000u});
    for (std::size_t i = 0; i < sv.size(); i += 4) {
      if (!std::isfinite(sv[i + 3]) || sv[i + 3] < 0) continue;  // bad values: test 1's
      ++total;
      if (sv[i + 3] > 0) ++sampled;
    }
  }
}

CaseResult runCase(const CheckPasses& passes, const CaseSpec& spec, const CheckOptions& o, double pThreshold,
                   const std::string& brdfName) {
  CaseResult r;
  r.set = spec.set.label;
  r.viewAngle = spec.angle, r.viewPhi = spec.phi;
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
  r.integralTolerance = std::min(o.integralCeiling, o.integralFloor + 3 * expected.spread);

  // The samples, then pdfBRDF and the albedo weight at the same directions.
  const CheckPasses::Samples s = passes.samples({spec.set.values, frame, spec.seed + 2});
  const SampleTally tally = tallySamples(s.directions, s.evaluated, bins, o.pdfTolerance);
  r.badValues += tally.badValues;
  const ChiSquareResult chi = chiSquareTest(tally.observed, expected.expected, expected.uncertainty);
  const std::vector<BinMismatch> worst = worstBins(tally.observed, expected, bins, 1);
  if (!worst.empty()) r.worstBin = worst.front();

  long sampled = tally.sampled, total = static_cast<long>(n) - tally.badValues;
  countMassDraws(passes, spec, frame, o.massDraws, sampled, total);
  r.sampledShare = total > 0 ? static_cast<double>(sampled) / total : 0;
  r.expectedShare = expected.total;
  r.massP = massPValue(sampled, total, expected.total, expected.spread);
  judgeCase(tally, chi, n, pThreshold, o, r);
  return r;
}

// A chi-square or mass failure must repeat with independent samples and bins:
// the false-failure rate per case is then threshold^2, while a wrong sampler
// (p ~ 0) still fails. Other failures are deterministic and not retried.
CaseResult runCaseWithRetry(const CheckPasses& passes, const CaseSpec& spec, const CheckOptions& o, double pThreshold,
                            const std::string& brdfName) {
  CaseResult r = runCase(passes, spec, o, pThreshold, brdfName);
  if (!r.failChiSquare && !r.failMass) return r;
  const CaseResult again =
      runCase(passes, {spec.set, spec.angle, spec.phi, spec.seed + 0x8000000u}, o, pThreshold, brdfName);
  if (r.failChiSquare && !again.failChiSquare) {
    r.chiSquare = again.chiSquare, r.dof = again.dof, r.pValue = again.pValue, r.worstBin = again.worstBin;
    r.failChiSquare = false;
  }
  if (r.failMass && !again.failMass) {
    r.sampledShare = again.sampledShare, r.expectedShare = again.expectedShare, r.massP = again.massP;
    r.failMass = false;
  }
  r.retried = true;
  return r;
}

// One scan of a parameter set (its own seed): the flags and the anisotropy share.
ScanResult scanSet(const CheckPasses& passes, const ParameterSet& set, std::uint32_t seed, const CheckOptions& o) {
  const std::vector<float> px = passes.scan({set.values, CheckFrame{}, seed}, o.scanMaxAngle, o.anisotropyRotation);
  ScanResult r;
  r.set = set.label;
  const int width = o.scanThetaStrata, height = o.scanPhiStrata;
  long changed = 0, compared = 0;
  for (std::size_t i = 0; i < px.size(); i += 4) {
    ++r.pixels;
    const int flags = static_cast<int>(px[i]);
    if (flags != 0 && r.bad() == 0) {
      const long pixel = static_cast<long>(i / 4);
      const int x = static_cast<int>(pixel % width), rowFromTop = static_cast<int>(pixel / width);
      r.firstBadTheta = (x + 0.5) / width * o.scanMaxAngle;
      r.firstBadPhi = (height - 1 - rowFromTop + 0.5) / height * 360.0;
    }
    r.badViews += flags != 0;
    r.badF += (flags & kScanBadF) != 0, r.badPdf += (flags & kScanBadPdf) != 0;
    r.badSample += (flags & kScanBadSample) != 0, r.badAtSample += (flags & kScanBadAtSample) != 0;
    if (flags == 0) ++compared, changed += px[i + 1] > o.anisotropyChange;
  }
  r.anisotropicShare = compared > 0 ? static_cast<double>(changed) / compared : 0;
  r.anisotropic = r.anisotropicShare > o.anisotropyShare;
  return r;
}

bool sameValues(const ParameterSet& a, const ParameterSet& b) {
  for (std::size_t i = 0; i < a.values.size(); ++i)
    if (a.values[i].value != b.values[i].value) return false;
  return true;
}

// The scanned sets: the end sets, then the corners and interior points that
// differ from every set before them.
std::vector<ParameterSet> scanSets(const std::vector<ParameterSet>& ends, const std::vector<Parameter>& params,
                                   const CheckOptions& o) {
  std::vector<ParameterSet> sets = ends;
  auto add = [&](const std::vector<ParameterSet>& more) {
    for (const ParameterSet& s : more)
      if (std::none_of(sets.begin(), sets.end(), [&](const ParameterSet& t) { return sameValues(s, t); }))
        sets.push_back(s);
  };
  add(cornerSets(params));
  add(interiorSets(params, o.interiorPoints, o.seed));
  return sets;
}

// The full cases: every end set at every view angle, at viewPhi and, for a set
// the scan found anisotropic, at the other azimuths too at anisotropicViewAngles.
std::vector<CaseSpec> caseSpecs(const std::vector<ParameterSet>& ends, const std::vector<ScanResult>& scans,
                                const CheckOptions& o) {
  std::vector<CaseSpec> specs;
  std::uint32_t caseIndex = 0;
  for (std::size_t k = 0; k < ends.size(); ++k)
    for (double angle : o.viewAngles) {
      std::vector<double> phis{o.viewPhi};
      const auto& extra = o.anisotropicViewAngles;
      if (scans[k].anisotropic && std::find(extra.begin(), extra.end(), angle) != extra.end())
        phis.insert(phis.end(), o.anisotropicViewPhis.begin(), o.anisotropicViewPhis.end());
      for (double phi : phis) {
        ++caseIndex;
        specs.push_back({ends[k], angle, phi, o.seed * 7919u + caseIndex * 4u});
      }
    }
  return specs;
}

}  // namespace

bool CheckReport::passed() const {
  return std::none_of(cases.begin(), cases.end(), [](const CaseResult& c) { return c.failed(); }) &&
         std::none_of(scans.begin(), scans.end(), [](const ScanResult& s) { return s.bad() > 0; });
}

int CheckReport::warnings() const {
  return static_cast<int>(
      std::count_if(cases.begin(), cases.end(), [](const CaseResult& c) { return c.warnAlbedo || c.warnReciprocity; }));
}

CheckReport runCheck(const CompiledBrdf& brdf, const CheckOptions& o) {
  if (!brdf.provided.hasPdf())
    throw ToolError("", brdf.displayName + ":" + std::to_string(brdf.provided.sampleLine) +
                            ": --check needs pdfBRDF next to sampleBRDF");
  const CheckPasses passes(
      brdf, {o.evalSide, o.pilotSide, o.sampleWidth, o.sampleHeight, o.scanThetaStrata, o.scanPhiStrata});
  const std::vector<ParameterSet> ends = endSets(brdf.parameters);
  CheckReport report;
  report.brdf = brdf.displayName;
  const std::vector<ParameterSet> scanned = scanSets(ends, brdf.parameters, o);
  for (std::size_t k = 0; k < scanned.size(); ++k)
    report.scans.push_back(scanSet(passes, scanned[k], o.seed * 104729u + static_cast<std::uint32_t>(k), o));
  const std::vector<CaseSpec> specs = caseSpecs(ends, report.scans, o);
  // Two statistical tests per case: the chi-square and the mass test.
  report.pThreshold = sidakLevel(o.familyLevel, static_cast<int>(2 * specs.size()));
  for (const CaseSpec& spec : specs)
    report.cases.push_back(runCaseWithRetry(passes, spec, o, report.pThreshold, brdf.displayName));
  return report;
}

}  // namespace ibl::brdf
