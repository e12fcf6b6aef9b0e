#include "brdf/pdf_integral.hpp"

#include <algorithm>
#include <cmath>

namespace ibl::brdf {

namespace {

// How a cell splits in four: into strips along phi, or into quarters (Theta:
// strips along theta, unused by the refinement but kept for symmetry).
enum class Split { Theta, Phi, Both };

struct Cell {
  SphereRect r;
  double coarse;            // midpoint value times solid angle
  std::vector<int> pilots;  // indices of the pilot samples inside
  Split split;              // how it splits when refined
};

// Midpoint in cos(theta) and phi, and the exact solid angle.
struct Node {
  double theta, phi, solidAngle;
};
Node midpointOf(const SphereRect& r) {
  const double dcos = 2 * std::sin(0.5 * (r.theta0 + r.theta1)) * std::sin(0.5 * (r.theta1 - r.theta0));
  const double c = std::cos(r.theta0) - 0.5 * dcos;
  return {std::acos(std::clamp(c, -1.0, 1.0)), 0.5 * (r.phi0 + r.phi1), dcos * (r.phi1 - r.phi0)};
}

// How a cell of this shape splits: into strips across its longer side when it
// is more than 64 times longer in phi (a lobe squeezed in phi at grazing angles
// lies in cells 1e5 times longer in phi than in theta), else into quarters.
// A strip that is still hunting a lobe narrower than itself keeps splitting
// along phi (see childSplit in integratePdf).
Split splitOf(const SphereRect& r) {
  const double t = r.theta1 - r.theta0, p = (r.phi1 - r.phi0) * std::sin(0.5 * (r.theta0 + r.theta1));
  return p > 64 * t ? Split::Phi : Split::Both;
}

// theta at fraction f of the way from theta0 to theta1 in cos(theta) (equal solid angles).
double thetaAt(const SphereRect& r, double f) {
  return std::acos(std::clamp(std::cos(r.theta0) + f * (std::cos(r.theta1) - std::cos(r.theta0)), -1.0, 1.0));
}

std::array<SphereRect, 4> quarters(const SphereRect& r, Split split) {
  std::array<SphereRect, 4> q;
  switch (split) {
    case Split::Phi:
      for (int i = 0; i < 4; ++i)
        q[i] = {r.theta0, r.theta1, r.phi0 + (r.phi1 - r.phi0) * i / 4, r.phi0 + (r.phi1 - r.phi0) * (i + 1) / 4};
      break;
    case Split::Theta:
      for (int i = 0; i < 4; ++i)
        q[i] = {i == 0 ? r.theta0 : thetaAt(r, i / 4.0), i == 3 ? r.theta1 : thetaAt(r, (i + 1) / 4.0), r.phi0, r.phi1};
      break;
    case Split::Both: {
      const double tm = thetaAt(r, 0.5), pm = 0.5 * (r.phi0 + r.phi1);
      q = {SphereRect{r.theta0, tm, r.phi0, pm}, SphereRect{r.theta0, tm, pm, r.phi1},
           SphereRect{tm, r.theta1, r.phi0, pm}, SphereRect{tm, r.theta1, pm, r.phi1}};
    }
  }
  return q;
}

// Which of quarters(r) holds the angles.
int quarterOf(const SphereRect& r, Split split, double theta, double phi) {
  const double fc = (std::cos(r.theta0) - std::cos(theta)) / (std::cos(r.theta0) - std::cos(r.theta1));
  const double fp = (phi - r.phi0) / (r.phi1 - r.phi0);
  const auto at = [](double f, int n) { return std::clamp(static_cast<int>(f * n), 0, n - 1); };
  switch (split) {
    case Split::Phi:
      return at(fp, 4);
    case Split::Theta:
      return at(fc, 4);
    default:
      return 2 * at(fc, 2) + at(fp, 2);
  }
}

bool bad(float v) {
  return !std::isfinite(v) || v < 0;
}

}  // namespace

FloatDirection unitFloatDirection(double x, double y, double z) {
  const float r[3] = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  float c[3][3];
  for (int i = 0; i < 3; ++i)
    c[i][0] = r[i], c[i][1] = std::nextafter(r[i], -2.0f), c[i][2] = std::nextafter(r[i], 2.0f);
  // The squares once each (the same double sums, in the same order, as squaring in the loop).
  double sq[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sq[i][j] = double(c[i][j]) * double(c[i][j]);
  int best[3] = {0, 0, 0};
  double bestError = 2;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double uv = sq[0][a] + sq[1][b];
      for (int k = 0; k < 3; ++k) {
        const double e = std::abs(uv + sq[2][k] - 1);
        if (e < bestError) bestError = e, best[0] = a, best[1] = b, best[2] = k;
      }
    }
  return {c[0][best[0]], c[1][best[1]], c[2][best[2]]};
}

FloatDirection directionOf(double theta, double phi) {
  const double s = std::sin(theta);
  return unitFloatDirection(s * std::cos(phi), s * std::sin(phi), std::cos(theta));
}

namespace {

// One integral's state: the cells still open, the directions of their midpoints
// (the coarse values), and the sums so far.
class AdaptiveIntegral {
 public:
  AdaptiveIntegral(const std::vector<SphereRect>& bins, const PdfEvaluator& pdf, const BinOfDirection& binOf,
                   const std::vector<PilotPoint>& pilots, const PdfIntegralOptions& o)
      : bins_(bins), pdf_(pdf), binOf_(binOf), pilots_(pilots), o_(o) {
    out_.perBin.assign(bins.size(), 0.0);
  }

  PdfIntegral run() {
    cells_ = initialCells();
    assignPilots();
    for (Cell& c : cells_) c.split = splitOf(c.r);
    std::vector<Node> nodes;
    for (const Cell& c : cells_) nodes.push_back(midpointOf(c.r));
    const std::vector<double> value = evaluate(nodes, coarseDirs_);
    for (std::size_t i = 0; i < cells_.size(); ++i) cells_[i].coarse = value[i];
    for (int round = 1; !cells_.empty(); ++round) {
      out_.rounds = round;
      if (cells_.size() * 4 > o_.maxPoints) trimToBudget();
      refine(round >= o_.maxRounds);
    }
    return out_;
  }

 private:
  // The pdf at the nodes' float32 directions (left in dirs) times their solid
  // angles; NaN, Inf or negative values count as bad and as zero.
  std::vector<double> evaluate(const std::vector<Node>& nodes, std::vector<FloatDirection>& dirs) {
    dirs.clear();
    dirs.reserve(nodes.size());
    for (const Node& n : nodes) dirs.push_back(directionOf(n.theta, n.phi));
    std::vector<float> v = pdf_(dirs);
    out_.points += nodes.size();
    std::vector<double> value(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (bad(v[i])) ++out_.badValues, v[i] = 0;
      value[i] = double(v[i]) * nodes[i].solidAngle;
    }
    raw_.swap(v);
    return value;
  }

  void accept(const FloatDirection& d, double value) {
    const int b = binOf_(d);
    if (b >= 0) out_.perBin[b] += value;
    out_.total += value;
  }

  // Round 0: k x k sub-cells per bin, equal in cos(theta) and in phi.
  std::vector<Cell> initialCells() const {
    std::vector<Cell> cells;
    const int k = o_.initialSplit;
    for (const SphereRect& b : bins_) {
      const double c0 = std::cos(b.theta0), c1 = std::cos(b.theta1);
      for (int i = 0; i < k; ++i) {
        const double ta = std::acos(std::clamp(c0 + (c1 - c0) * i / k, -1.0, 1.0));
        const double tb = std::acos(std::clamp(c0 + (c1 - c0) * (i + 1) / k, -1.0, 1.0));
        for (int j = 0; j < k; ++j)
          cells.push_back({{ta, tb, b.phi0 + (b.phi1 - b.phi0) * j / k, b.phi0 + (b.phi1 - b.phi0) * (j + 1) / k},
                           0,
                           {},
                           Split::Both});
      }
    }
    return cells;
  }

  // Each pilot sample goes to the initial sub-cell of its bin that holds it.
  void assignPilots() {
    const int k = o_.initialSplit;
    for (std::size_t p = 0; p < pilots_.size(); ++p) {
      const PilotPoint& q = pilots_[p];
      if (q.bin < 0 || q.bin >= static_cast<int>(bins_.size())) continue;
      const SphereRect& b = bins_[q.bin];
      const double c0 = std::cos(b.theta0), c1 = std::cos(b.theta1);
      const int i = std::clamp(static_cast<int>((c0 - std::cos(q.theta)) / (c0 - c1) * k), 0, k - 1);
      const int j = std::clamp(static_cast<int>((q.phi - b.phi0) / (b.phi1 - b.phi0) * k), 0, k - 1);
      cells_[static_cast<std::size_t>(q.bin) * k * k + i * k + j].pilots.push_back(static_cast<int>(p));
    }
  }

  // A pilot sample inside whose pdf no quadrature point comes near: a lobe missed.
  bool missesPilots(const Cell& c, const float* pdfs) const {
    float pilotPdf = 0, seen = 0;
    for (int p : c.pilots) pilotPdf = std::max(pilotPdf, pilots_[p].pdf);
    for (int q = 0; q < 4; ++q) seen = std::max(seen, pdfs[q]);
    return seen < 0.01f * pilotPdf;
  }

  // A strip that misses its pilot, or whose four strips put most of their value
  // in one (a lobe narrower than a strip), is cut into strips again: a lobe
  // squeezed in phi and long in theta (GGX alpha 1e-4 near the horizon) then
  // stays inside one cell with its pilot sample, where quartering would leave
  // most of its length in cells without one, whose midpoints all miss it.
  Split childSplit(const Cell& c, const float* pdfs, const double* fine, const SphereRect& child) const {
    if (c.split == Split::Phi) {
      double sum = 0, top = 0;
      for (int q = 0; q < 4; ++q) sum += std::abs(fine[q]), top = std::max(top, std::abs(fine[q]));
      if (missesPilots(c, pdfs) || (sum > 0 && top > 0.5 * sum)) return Split::Phi;
    }
    return splitOf(child);
  }

  // Over budget: the cells holding pilots, then the largest, stay open; the
  // others count with their midpoint value, unresolved.
  void trimToBudget() {
    std::vector<std::size_t> idx(cells_.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) {
      return cells_[a].pilots.size() != cells_[b].pilots.size() ? cells_[a].pilots.size() > cells_[b].pilots.size()
                                                                : cells_[a].coarse > cells_[b].coarse;
    });
    std::vector<Cell> kept;
    std::vector<FloatDirection> keptDirs;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (k < o_.maxPoints / 4) {
        kept.push_back(cells_[idx[k]]), keptDirs.push_back(coarseDirs_[idx[k]]);
      } else {
        accept(coarseDirs_[idx[k]], cells_[idx[k]].coarse);
        ++out_.unresolvedCells;
      }
    }
    cells_.swap(kept), coarseDirs_.swap(keptDirs);
  }

  // One round: the quarters of every open cell; a cell whose quarters agree
  // with its midpoint is done (its quarters counted), the others open next round.
  void refine(bool last) {
    std::vector<Node> nodes;
    std::vector<SphereRect> children;
    nodes.reserve(4 * cells_.size());
    children.reserve(4 * cells_.size());
    for (const Cell& c : cells_)
      for (const SphereRect& q : quarters(c.r, c.split)) children.push_back(q), nodes.push_back(midpointOf(q));
    std::vector<FloatDirection> dirs;
    const std::vector<double> value = evaluate(nodes, dirs);
    std::vector<Cell> open;
    std::vector<FloatDirection> openDirs;
    open.reserve(4 * cells_.size());
    openDirs.reserve(4 * cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      double fine = 0;
      for (int q = 0; q < 4; ++q) fine += value[4 * i + q];
      const bool done = std::abs(fine - cells_[i].coarse) <= o_.cellTolerance && !missesPilots(cells_[i], &raw_[4 * i]);
      if (!done && last) ++out_.unresolvedCells;
      std::array<std::vector<int>, 4> split;
      if (!done && !last)
        for (int p : cells_[i].pilots)
          split[quarterOf(cells_[i].r, cells_[i].split, pilots_[p].theta, pilots_[p].phi)].push_back(p);
      for (int q = 0; q < 4; ++q) {
        if (done || last)
          accept(dirs[4 * i + q], value[4 * i + q]);
        else
          open.push_back({children[4 * i + q], value[4 * i + q], std::move(split[q]),
                          childSplit(cells_[i], &raw_[4 * i], &value[4 * i], children[4 * i + q])}),
              openDirs.push_back(dirs[4 * i + q]);
      }
    }
    cells_.swap(open), coarseDirs_.swap(openDirs);
  }

  const std::vector<SphereRect>& bins_;
  const PdfEvaluator& pdf_;
  const BinOfDirection& binOf_;
  const std::vector<PilotPoint>& pilots_;
  const PdfIntegralOptions& o_;
  PdfIntegral out_;
  std::vector<Cell> cells_;
  std::vector<FloatDirection> coarseDirs_;  // the open cells' midpoint directions
  std::vector<float> raw_;                  // the pdf values of the last evaluation
};

}  // namespace

PdfIntegral integratePdf(const std::vector<SphereRect>& bins, const PdfEvaluator& pdf, const BinOfDirection& binOf,
                         const std::vector<PilotPoint>& pilots, const PdfIntegralOptions& o) {
  return AdaptiveIntegral(bins, pdf, binOf, pilots, o).run();
}

}  // namespace ibl::brdf
