#pragma once
// PASS / WARN / FAIL from a metrics result, with idiff's exit codes
// (0 pass, 1 warn, 2 fail; 3 and 4 are the tool's input errors).
//
// Thresholds apply to one metric, overall value; a value beyond a threshold
// (greater for every metric, lower for PSNR) gives that verdict, a value equal
// to it passes. Whatever the thresholds:
//  - a NaN or Inf in the test image (inside the mask) is a FAIL: a renderer
//    that produced one is broken, like idiff, where a NaN difference fails;
//  - a NaN or Inf in the reference alone is at least a WARN: those pixels
//    were not compared, so the comparison is incomplete;
//  - no pixel compared at all is a FAIL: nothing was verified.
#include <optional>
#include <string>

#include "metrics/image_metrics.hpp"
#include "metrics/metric_kind.hpp"

namespace ibl {

enum class Verdict : int { Pass = 0, Warn = 1, Fail = 2 };

// idiff's codes for inputs that cannot be compared and files that cannot be read.
enum CompareExitCode : int { kExitSizeMismatch = 3, kExitUnreadable = 4 };

struct Thresholds {
  Metric metric = Metric::Mse;
  std::optional<double> warn, fail;
};

struct Judgement {
  Verdict verdict = Verdict::Pass;
  double value = 0.0;  // the thresholded metric, overall
  std::string reason;  // why not PASS ("" when PASS)
};

std::string_view verdictName(Verdict verdict);  // "PASS", "WARN", "FAIL"

// An error message when warn is stricter than fail would make no sense
// (warn above fail, or below it for PSNR); empty when the pair is usable.
std::string thresholdProblem(const Thresholds& thresholds);

Judgement judge(const ImageMetrics& metrics, const Thresholds& thresholds);

}  // namespace ibl
