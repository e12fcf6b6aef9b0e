#pragma once
// --check's bins on the sphere (no GL): rings of theta around N, one edge at the
// horizon and the others at quantiles of a pilot sample set, each ring cut into
// sectors at its pilot's phi quantiles. Narrow lobes get narrow bins, but none
// narrower than a few float32 steps of L (what a float direction resolves).
// The model is Mitsuba 3's ChiSquareTest domain, with bins that follow the lobe
// instead of a fixed grid.
#include <vector>

#include "brdf/pdf_integral.hpp"

namespace ibl::brdf {

inline constexpr int kMaxBins = 4096;

struct Angles {
  double theta, phi;  // theta from N, phi from X, radians
};
// Angles around N (frame X, Y, N = the axes) of a direction, in double.
Angles anglesOf(double x, double y, double z);

struct SphereBins {
  std::vector<double> thetaEdges;             // rings + 1 edges, 0 to pi
  std::vector<std::vector<double>> phiEdges;  // per ring, -pi to pi
  std::vector<int> ringStart;                 // first bin of each ring, then the count

  int rings() const { return static_cast<int>(thetaEdges.size()) - 1; }
  int count() const { return ringStart.empty() ? 0 : ringStart.back(); }
  int binOf(const Angles& a) const;
  std::vector<SphereRect> rects() const;  // bin order: ring by ring, sectors by phi
  // The smallest phi a float32 direction resolves over the ring (the coarser of its edges).
  double phiStep(int ring) const;
};

// Bins from the pilot samples' angles. Neighbouring cells differ in width by at
// most 3x, or 5x, 8x, 16x where a finer ratio makes more than kMaxBins bins (the
// result may still exceed it; the caller refuses that).
SphereBins pilotBins(const std::vector<Angles>& pilot);

// The pieces, exposed for tests.
// Edges at quantiles of `values` over [lo, hi]: `cells` equal-probability cells
// plus tail quantiles; uniform edges when there are too few values.
std::vector<double> quantileEdges(std::vector<double> values, int cells, double lo, double hi);
// The float32 step along theta of a direction at theta (floored near pole and horizon).
double thetaResolution(double theta);
// The same along phi.
double phiResolution(double theta);

}  // namespace ibl::brdf
