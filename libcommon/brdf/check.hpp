#pragma once
// brdf-compile --check: numerical validation of a BRDF on the GPU, over view
// angles down to grazing and over parameter sets (the defaults, then each float
// at the ends of its range and each bool flipped, the others at their values):
//   1. no NaN, Inf or negative BRDF value or pdf;
//   2. chi-square of sampleBRDF's directions, binned on the sphere, against the
//      integral of pdfBRDF over each bin (a failure counts only when it repeats
//      with an independent seed); and that pdf integrates to at most 1;
//   3. the pdf sampleBRDF returns equals pdfBRDF of the same direction;
//   4. (warnings) reciprocity and directional albedo at most 1.
// Bins are rings of theta around N (one edge at the horizon, others at quantiles
// of a pilot sample set drawn with another seed) cut into sectors at the pilot's
// phi quantiles, so narrow lobes get narrow bins, but none narrower than a few
// float32 steps of L; the integral over each is adaptive (brdf/pdf_integral.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"

namespace ibl::brdf {

struct CheckOptions {
  int sampleWidth = 512, sampleHeight = 256;                       // chi-square samples per case: their product
  int pilotSide = 128;                                             // pilot samples: its square
  int evalSide = 128;                                              // random (L, V) pairs for values and reciprocity
  std::vector<double> viewAngles = {0.0, 30.0, 60.0, 80.0, 89.9};  // degrees from N
  double viewPhi = 0.5;                                            // radians from X (breaks symmetry)
  double familyLevel = 0.01;          // chance of a false failure over the whole run (Sidak-corrected)
  double pdfTolerance = 1e-2;         // relative |pdf_sample - pdfBRDF| allowed
  double mismatchFraction = 1e-3;     // share of samples allowed to exceed it (float noise)
  double integralTolerance = 1e-2;    // pdf integral allowed over 1 (quadrature error)
  double quadratureTolerance = 0.01;  // expected samples a quadrature sub-cell may be off before it is split
  double reciprocityTolerance = 1e-3;
  std::uint32_t seed = 1;
};

struct CaseResult {
  std::string set;  // "defaults", "alpha=0.0001", ...
  double viewAngle = 0;
  long badValues = 0;  // NaN, Inf or negative f or pdf
  double chiSquare = 0, pValue = 1;
  int dof = 0;
  double pdfIntegral = 0;
  long quadraturePoints = 0, unresolvedCells = 0;  // the pdf integral's work, and sub-cells left over tolerance
  double mismatchShare = 0, maxMismatch = 0;       // test 3
  double albedo = 0, albedoError = 0;              // max channel, and its standard error
  double reciprocity = 0;                          // max relative error
  bool failValues = false, failChiSquare = false, failIntegral = false, failMismatch = false;
  bool warnAlbedo = false, warnReciprocity = false;
  bool retried = false;  // the chi-square was repeated with another seed
  bool failed() const { return failValues || failChiSquare || failIntegral || failMismatch; }
};

struct CheckReport {
  std::string brdf;
  double pThreshold = 0;
  std::vector<CaseResult> cases;
  bool passed() const;
  int warnings() const;
};

// Needs a current GL context. Throws ToolError when the BRDF has no pdfBRDF.
// The text and JSON views of the report: brdf/check_report.hpp.
CheckReport runCheck(const CompiledBrdf& brdf, const CheckOptions& options = {});

}  // namespace ibl::brdf
