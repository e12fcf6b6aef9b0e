#pragma once
// The integral of a pdf over bins on the sphere, for --check's chi-square
// (libcommon/brdf/check.cpp). Each bin, a (theta, phi) rectangle around N, is cut
// into sub-cells; a sub-cell whose midpoint value differs from the sum over its
// four quarters by more than `cellTolerance` is split again, up to `maxRounds`
// rounds and `maxPoints` evaluations per round (bounded work). A lobe narrower
// than its bin (GGX alpha 1e-4 at grazing: 3.5e-7 rad across) is then resolved
// without refining the flat rest of the sphere.
//
// Each quadrature point counts towards the bin of its float32 direction, the
// direction the pdf is evaluated at, and binned the way the sampled directions
// are: where a lobe is a few float32 steps of L wide, points and samples then
// fall on the same side of every bin edge.
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace ibl::brdf {

struct SphereRect {
  double theta0, theta1, phi0, phi1;  // radians, theta from N, phi from X
};

using FloatDirection = std::array<float, 3>;
// pdf values at directions (in the frame X, Y, N = x, y, z); NaN, Inf or a
// negative value counts as bad and as zero.
using PdfEvaluator = std::function<std::vector<float>(const std::vector<FloatDirection>&)>;
// The bin of a direction, or -1 for none (the direction's angles outside every bin).
using BinOfDirection = std::function<int(const FloatDirection&)>;

// A pilot sample (drawn with its own seed, independent of the tested samples)
// with the pdf the sampler gave it: a sub-cell holding one whose quadrature
// points all see under 1% of that pdf has missed a lobe between them, and is
// split until a point finds it.
struct PilotPoint {
  double theta, phi;
  int bin;
  float pdf;
};

struct PdfIntegralOptions {
  int initialSplit = 8;             // sub-cells per bin along theta and along phi before refining
  double cellTolerance = 1e-7;      // |coarse - fine| per sub-cell above which it is split
  int maxRounds = 28;               // refinement rounds (each halves a cell along both angles)
  std::size_t maxPoints = 1 << 20;  // evaluations per round; the largest errors are refined first
};

struct PdfIntegral {
  std::vector<double> perBin;  // integral over each bin
  double total = 0;
  long badValues = 0;
  long unresolvedCells = 0;  // accepted over the tolerance (rounds or points ran out)
  std::size_t points = 0;    // pdf evaluations in all
  int rounds = 0;
};

PdfIntegral integratePdf(const std::vector<SphereRect>& bins, const PdfEvaluator& pdf, const BinOfDirection& binOf,
                         const std::vector<PilotPoint>& pilots, const PdfIntegralOptions& options = {});

// A unit vector in float32: of the floats within one step of each component,
// the triple whose length is nearest 1. Plain rounding leaves |v| - 1 ~ 6e-8, and
// a BRDF that forms L + V from unit-length inputs (a half vector at grazing,
// where L + V is 3e-3 long) then tilts H by 2e-5 rad: a fifth of GGX alpha 1e-4.
FloatDirection unitFloatDirection(double x, double y, double z);
// The direction of angles (theta from z, phi from x), as unitFloatDirection.
FloatDirection directionOf(double theta, double phi);

}  // namespace ibl::brdf
