#include "brdf/check_bins.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace ibl::brdf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kQuantileCells = 16;  // rings, and sectors per ring, from the pilot's quantiles

// The float32 step of a value: what a pdf computed from a direction's
// components in float can tell apart.
double floatStep(double c) {
  const float f = std::abs(static_cast<float>(c));
  return double(std::nextafter(f, 2.0f * f + 1.0f)) - double(f);
}

}  // namespace

// Edges at quantiles of the values over [lo, hi]: `cells` equal-probability
// cells, plus tail quantiles (1/64 and 1/256 from each end, where there are
// enough values), so mass piled against an end (a lobe at the horizon) gets
// narrow cells too. Uniform edges when there are too few values.
std::vector<double> quantileEdges(std::vector<double> v, int cells, double lo, double hi) {
  std::vector<double> e{lo, hi};
  if (v.size() >= static_cast<std::size_t>(cells) * 8) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))]; };
    for (int k = 1; k < cells; ++k) e.push_back(at(double(k) / cells));
    for (double tail : {1.0 / 64, 1.0 / 256})
      if (tail * v.size() >= 8) e.push_back(at(tail)), e.push_back(at(1 - tail));
  } else {
    for (int k = 1; k < cells; ++k) e.push_back(lo + (hi - lo) * k / cells);
  }
  std::sort(e.begin(), e.end());
  return e;
}

// The smallest angle a float32 direction at theta resolves, along theta and
// along phi: a component's step over its rate of change, the coarser of the
// two components (a pdf may use either; GGX at grazing uses l + v, whose x and y
// cancel). Derivatives are floored at 1e-3, so the step stays finite at the
// horizon and the pole.
double thetaResolution(double theta) {
  const double s = std::sin(theta), c = std::cos(theta);
  return std::max(floatStep(s) / std::max(std::abs(c), 1e-3), floatStep(c) / std::max(s, 1e-3));
}
double phiResolution(double theta) {
  const double s = std::sin(theta);
  return floatStep(s) / std::max(s, 1e-3);
}

namespace {

// Splits cells much wider than a neighbour geometrically, so that no cell is more
// than kMaxRatio times wider than the next: a lobe's tail, next to a narrow
// quantile cell, then meets cells no wider than its distance to the lobe, and
// the midpoint sub-cells resolve it. Zero-width cells are dropped first.
// A narrow cluster of pilot values inside a much wider cell (a lobe squeezed
// in phi at grazing angles, holding less mass than one quantile cell) gets
// edges of its own, so the refinement below resolves it.
std::vector<double> clusterEdges(std::vector<double> edges, std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t cells = edges.size() - 1;
  for (std::size_t i = 0; i < cells; ++i) {
    const auto lo = std::lower_bound(values.begin(), values.end(), edges[i]);
    const auto hi = std::lower_bound(values.begin(), values.end(), edges[i + 1]);
    const std::size_t n = static_cast<std::size_t>(hi - lo);
    if (n < 8) continue;
    const double a = *(lo + n / 20), b = *(lo + n - 1 - n / 20), w = edges[i + 1] - edges[i];
    if (b - a < 0.25 * w) {
      const double pad = 0.5 * (b - a) + 1e-6;
      edges.push_back(std::max(edges[i], a - pad));
      edges.push_back(std::min(edges[i + 1], b + pad));
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

// Bins narrower than these many float32 steps of L hold too few distinct
// directions: the sampler's and the quadrature's roundings then decide counts.
constexpr double kThetaResolutionCells = 4;
// Along phi the sampler's own rounding (L through the frame and normalize) moves
// directions by about a step too; so do the quadrature's, differently: 32 steps.
constexpr double kPhiResolutionCells = 32;

// Edges closer than minWidth(x) to the previous one are dropped; `keep` (the
// horizon) always stays, its too-close neighbour going instead.
std::vector<double> dropNarrowCells(std::vector<double> e, const std::function<double(double)>& minWidth,
                                    std::optional<double> keep) {
  std::sort(e.begin(), e.end());
  std::vector<double> u{e.front()};
  for (double x : e) {
    const bool kept = keep && x == *keep;
    if (kept && u.size() > 1 && x < u.back() + minWidth(u.back())) u.pop_back();
    if (kept || x > u.back() + std::max(1e-12, minWidth(u.back()))) u.push_back(x);
  }
  if (u.back() < e.back()) {
    if (u.size() > 2 && e.back() < u.back() + minWidth(u.back()) && !(keep && u.back() == *keep)) u.pop_back();
    if (u.back() < e.back()) u.push_back(e.back());
  }
  return u;
}

// cyclic: the first and last cells are neighbours (phi wraps around).
std::vector<double> refineEdges(std::vector<double> e, bool cyclic, double kMaxRatio,
                                const std::function<double(double)>& minWidth, std::optional<double> keep = {}) {
  std::vector<double> u = dropNarrowCells(std::move(e), minWidth, keep);
  for (bool changed = true; changed && u.size() < 400;) {
    changed = false;
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
      const double w = u[i + 1] - u[i];
      const double first = u[1] - u[0], last = u[u.size() - 1] - u[u.size() - 2];
      const double left = i > 0 ? u[i] - u[i - 1] : (cyclic ? last : w);
      const double right = i + 2 < u.size() ? u[i + 2] - u[i + 1] : (cyclic ? first : w);
      // The cut leaves a remainder no narrower than the neighbour (else it is cut
      // in half): a sliver of a few float32 steps would undo dropNarrowCells.
      if (w > kMaxRatio * left * 1.0001) {
        u.insert(u.begin() + i + 1, w - kMaxRatio * left >= left ? u[i] + kMaxRatio * left : u[i] + 0.5 * w);
        changed = true;
      } else if (w > kMaxRatio * right * 1.0001) {
        u.insert(u.begin() + i + 1, w - kMaxRatio * right >= right ? u[i + 1] - kMaxRatio * right : u[i] + 0.5 * w);
        changed = true;
      }
    }
  }
  return u;
}

int findCell(const std::vector<double>& edges, double x) {
  const auto it = std::upper_bound(edges.begin() + 1, edges.end() - 1, x);
  return static_cast<int>(it - edges.begin()) - 1;
}

}  // namespace

int SphereBins::binOf(const Angles& a) const {
  const int ring = findCell(thetaEdges, a.theta);
  return ringStart[ring] + findCell(phiEdges[ring], a.phi);
}

std::vector<SphereRect> SphereBins::rects() const {
  std::vector<SphereRect> r;
  for (int ring = 0; ring < rings(); ++ring)
    for (std::size_t sec = 0; sec + 1 < phiEdges[ring].size(); ++sec)
      r.push_back({thetaEdges[ring], thetaEdges[ring + 1], phiEdges[ring][sec], phiEdges[ring][sec + 1]});
  return r;
}

double SphereBins::phiStep(int ring) const {
  return std::max(phiResolution(thetaEdges[ring]), phiResolution(thetaEdges[ring + 1]));
}

Angles anglesOf(double x, double y, double z) {
  return {std::atan2(std::sqrt(x * x + y * y), z), std::atan2(y, x)};
}

namespace {

// The sectors of one ring: the phi quantiles of the ring's pilot samples, or of
// the nearest rings' when the ring has too few for its own (a lobe's edge),
// widening until there are enough; narrow pilot clusters get edges of their own.
std::vector<double> ringSectors(const std::vector<Angles>& pilot, const std::vector<double>& thetaEdges, int ring,
                                double ratio) {
  const int rings = static_cast<int>(thetaEdges.size()) - 1;
  std::vector<double> own;
  for (const Angles& a : pilot)
    if (findCell(thetaEdges, a.theta) == ring) own.push_back(a.phi);
  std::vector<double> phis = own;
  for (int grow = 1; phis.size() < static_cast<std::size_t>(kQuantileCells) * 8 && grow <= rings; ++grow) {
    const double lo = thetaEdges[std::max(0, ring - grow)], hi = thetaEdges[std::min(rings, ring + 1 + grow)];
    phis.clear();
    for (const Angles& a : pilot)
      if (a.theta >= lo && a.theta < hi) phis.push_back(a.phi);
  }
  const double phiStep =
      kPhiResolutionCells * std::max(phiResolution(thetaEdges[ring]), phiResolution(thetaEdges[ring + 1]));
  return refineEdges(clusterEdges(quantileEdges(phis, kQuantileCells, -kPi, kPi), own), true, ratio,
                     [&](double) { return phiStep; });
}

}  // namespace

SphereBins pilotBins(const std::vector<Angles>& pilot) {
  std::vector<double> thetas;
  for (const Angles& a : pilot) thetas.push_back(a.theta);
  SphereBins b;
  for (double ratio : {3.0, 5.0, 8.0, 16.0}) {
    b.thetaEdges = quantileEdges(thetas, kQuantileCells, 0, kPi);
    b.thetaEdges.push_back(kPi / 2);  // the horizon is always an edge: the pdf usually stops there
    b.thetaEdges = refineEdges(
        b.thetaEdges, false, ratio, [](double t) { return kThetaResolutionCells * thetaResolution(t); }, kPi / 2);
    const int rings = b.rings();
    b.phiEdges.assign(rings, {});
    b.ringStart.assign(rings + 1, 0);
    for (int ring = 0; ring < rings; ++ring) {
      b.phiEdges[ring] = ringSectors(pilot, b.thetaEdges, ring, ratio);
      b.ringStart[ring + 1] = b.ringStart[ring] + static_cast<int>(b.phiEdges[ring].size()) - 1;
    }
    if (b.count() <= kMaxBins) break;
  }
  return b;
}

}  // namespace ibl::brdf
