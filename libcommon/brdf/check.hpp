#pragma once
// brdf-compile --check: numerical validation of a BRDF on the GPU. Full cases
// run over view angles down to grazing and over the end sets (the defaults, then
// each float at the ends of its range and each bool flipped, the others at their
// values), at one azimuth, and at more where the value scan finds the set
// anisotropic:
//   1. no NaN, Inf or negative BRDF value or pdf;
//   2. chi-square of sampleBRDF's directions, binned on the sphere, against the
//      integral of pdfBRDF over each bin; the share of samples the sampler
//      returns (pdf > 0) against that integral (the mass test); a statistical
//      failure counts only when it repeats with an independent seed; and the
//      integral at most 1 plus the quadrature's uncertainty;
//   3. the pdf sampleBRDF returns equals pdfBRDF of the same direction;
//   4. (warnings) reciprocity and directional albedo at most 1.
// The value scan repeats test 1 over many more views (one per pixel) and over
// the end sets, the corners of the parameter box and seeded interior points.
// Bins are rings of theta around N (one edge at the horizon, others at quantiles
// of a pilot sample set drawn with another seed) cut into sectors at the pilot's
// phi quantiles, so narrow lobes get narrow bins, but none narrower than a few
// float32 steps of L; the integral over each is adaptive (brdf/pdf_integral.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/check_tally.hpp"
#include "brdf/compiled_brdf.hpp"

namespace ibl::brdf {

struct CheckOptions {
  int sampleWidth = 512, sampleHeight = 256;                       // chi-square samples per case: their product
  int pilotSide = 128;                                             // pilot samples: its square
  int evalSide = 128;                                              // random (L, V) pairs for values and reciprocity
  std::vector<double> viewAngles = {0.0, 30.0, 60.0, 80.0, 89.9};  // degrees from N
  double viewPhi = 0.5;                                            // radians from X (breaks symmetry)
  // Anisotropic sets also at these azimuths, at these view angles (with viewPhi:
  // three azimuths 60 degrees apart, half a turn for BRDFs symmetric under
  // phi + pi; two angles, not five, to keep a check under 30 s on llvmpipe).
  std::vector<double> anisotropicViewPhis = {0.5 + 1.0471975511965976, 0.5 + 2.0943951023931953};
  std::vector<double> anisotropicViewAngles = {60.0, 89.9};
  double familyLevel = 0.01;       // chance of a false failure over the whole run (Sidak-corrected)
  double pdfTolerance = 1e-2;      // relative |pdf_sample - pdfBRDF| allowed
  double mismatchFraction = 1e-3;  // share of samples allowed to exceed it (float noise)
  // The pdf integral may exceed 1 by integralFloor plus 3 times the quadrature's
  // uncertainty (the two integrals' difference), never by more than integralCeiling.
  double integralFloor = 1e-3, integralCeiling = 1e-2;
  int massDraws = 2;  // sample draws counted by the mass test (the first is the chi-square's)
  // The value scan: views in scanThetaStrata x scanPhiStrata strata over theta in
  // [0, scanMaxAngle] and phi in [0, 2 pi), one per pixel; interiorPoints seeded
  // points of the parameter box besides its corners.
  int scanThetaStrata = 256, scanPhiStrata = 128;
  double scanMaxAngle = 89.9;
  int interiorPoints = 8;
  // A set is anisotropic when f changes by more than a factor 2 (relative change
  // anisotropyChange) for over anisotropyShare of the scan's pixels as the frame
  // turns by anisotropyRotation about N. A factor, not 1%: near-delta isotropic
  // lobes (GGX alpha 1e-4 at grazing) change by a few % from the frame's rounding.
  double anisotropyRotation = 1.0, anisotropyChange = 0.5, anisotropyShare = 0.01;
  double quadratureTolerance = 0.01;  // expected samples a quadrature sub-cell may be off before it is split
  double reciprocityTolerance = 1e-3;
  std::uint32_t seed = 1;
};

struct CaseResult {
  std::string set;  // "defaults", "alpha=0.0001", ...
  double viewAngle = 0, viewPhi = 0;
  long badValues = 0;  // NaN, Inf or negative f or pdf
  double chiSquare = 0, pValue = 1;
  int dof = 0;
  double pdfIntegral = 0, integralTolerance = 0;  // the larger of the two integrals, and what it may exceed 1 by
  double sampledShare = 0, expectedShare = 0, massP = 1;  // the mass test: samples with pdf > 0 against the integral
  long quadraturePoints = 0, unresolvedCells = 0;         // the pdf integral's work, and sub-cells left over tolerance
  double mismatchShare = 0, maxMismatch = 0;              // test 3
  double albedo = 0, albedoError = 0;                     // max channel, and its standard error
  double reciprocity = 0;                                 // max relative error
  BinMismatch worstBin;                                   // the bin adding most to the chi-square (bin -1: none)
  bool failValues = false, failChiSquare = false, failIntegral = false, failMismatch = false, failMass = false;
  bool warnAlbedo = false, warnReciprocity = false;
  bool retried = false;  // the chi-square or the mass test was repeated with another seed
  bool failed() const { return failValues || failChiSquare || failIntegral || failMismatch || failMass; }
};

// The value scan of one parameter set: pixels where f, pdfBRDF, the sampler, or f
// and pdfBRDF at the sampled L were NaN, Inf or negative, and the first such view.
struct ScanResult {
  std::string set;
  long pixels = 0, badF = 0, badPdf = 0, badSample = 0, badAtSample = 0;
  long badViews = 0;                          // views with any of the four (one view may count in several)
  double firstBadTheta = 0, firstBadPhi = 0;  // degrees (stratum centre)
  double anisotropicShare = 0;                // pixels whose f changed by over a factor 2 as the frame turned
  bool anisotropic = false;
  long bad() const { return badViews; }
};

struct CheckReport {
  std::string brdf;
  double pThreshold = 0;
  std::vector<CaseResult> cases;
  std::vector<ScanResult> scans;
  bool passed() const;
  int warnings() const;
};

// Needs a current GL context. Throws ToolError when the BRDF has no pdfBRDF.
// The text and JSON views of the report: brdf/check_report.hpp.
CheckReport runCheck(const CompiledBrdf& brdf, const CheckOptions& options = {});

}  // namespace ibl::brdf
