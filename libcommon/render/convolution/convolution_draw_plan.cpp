#include "render/convolution/convolution_draw_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ibl::render {

namespace {

// llvmpipe's counter, measured (tests/unit/gl_lane_probe_test): a loop runs one pass per
// iteration some lane is in and one more with every lane out (its exit), each pass costing 1
// plus the loops in its body, and a loop in a pass no lane takes (or behind an if or continue
// no lane takes) still runs its exit pass: 1 plus that of the loops in it. The texel loop's body
// holds two loops of one inner loop each (the flat test's, the sub-cell rows'): 2 each unused.
constexpr long long kUnusedNest = 2;
// A texel no lane subdivides, and the texel loop's exit pass.
constexpr long long kFarTexelIterations = 1 + 2 * kUnusedNest;

long long testIterations(int t) {
  return t > 0 ? static_cast<long long>(t) * (t + 2) + 2 : kUnusedNest;
}

}  // namespace

long long farTexelIterations() {
  return kFarTexelIterations;
}

namespace {

// Directions bucketed by the cube face of their major axis and a G x G grid on it, so a
// block asks only the buckets near its lanes' mirror directions for texels.
class DirectionBuckets {
 public:
  DirectionBuckets(const TexelList& list) {
    grid_ = std::clamp(list.faceSize / 4, 1, 64);
    members_.resize(6 * grid_ * grid_);
    for (std::size_t k = 0; k < list.texels.size(); ++k) {
      const float* w = list.texels[k].world;
      members_[bucketOf(glm::dvec3(w[0], w[1], w[2]))].push_back(static_cast<int>(k));
    }
    centres_.resize(members_.size());
    for (std::size_t b = 0; b < members_.size(); ++b) {
      glm::dvec3 sum(0);
      for (int k : members_[b]) sum += world(list, k);
      if (members_[b].empty()) continue;
      centres_[b] = glm::length(sum) > 0 ? glm::normalize(sum) : world(list, members_[b][0]);
      for (int k : members_[b])
        radius_ = std::max(radius_, std::acos(std::clamp(glm::dot(centres_[b], world(list, k)), -1.0, 1.0)));
    }
  }
  static glm::dvec3 world(const TexelList& list, int k) {
    const float* w = list.texels[k].world;
    return glm::dvec3(w[0], w[1], w[2]);
  }
  // Every bucket with a member whose centre may be within `angle` of `axis`.
  template <typename F>
  void forEachNear(const glm::dvec3& axis, double angle, F&& f) const {
    const double limit = angle + radius_;
    const double cosLimit = limit >= M_PI ? -2.0 : std::cos(limit);
    for (std::size_t b = 0; b < members_.size(); ++b)
      if (!members_[b].empty() && glm::dot(axis, centres_[b]) > cosLimit) f(members_[b]);
  }

 private:
  std::size_t bucketOf(const glm::dvec3& d) const {
    const glm::dvec3 a = glm::abs(d);
    int face;
    double u, v;
    if (a.x >= a.y && a.x >= a.z) {
      face = d.x > 0 ? 0 : 1, u = d.y / a.x, v = d.z / a.x;
    } else if (a.y >= a.z) {
      face = d.y > 0 ? 2 : 3, u = d.x / a.y, v = d.z / a.y;
    } else {
      face = d.z > 0 ? 4 : 5, u = d.x / a.z, v = d.y / a.z;
    }
    const auto cell = [&](double c) { return std::clamp(static_cast<int>((c + 1) / 2 * grid_), 0, grid_ - 1); };
    return static_cast<std::size_t>((face * grid_ + cell(v)) * grid_ + cell(u));
  }
  int grid_ = 1;
  std::vector<std::vector<int>> members_;
  std::vector<glm::dvec3> centres_;
  double radius_ = 0;  // the largest angle from a bucket's centre to a member's
};

// What a lane (pixel) of the block may do: its possible bands' K, radius and flat-test T.
struct Lane {
  glm::dvec3 mirror;
  std::array<bool, kProbeViews> bands{};  // the bands it may be in (float rounding at the edges)
  double radius = -1;                     // the largest radius of those that subdivide; < 0: none
};

Lane laneOf(const ShadingPixel& p, const ConvolutionDefinition& d) {
  Lane lane;
  lane.mirror = p.mirror;
  // The shader: band = the number of i with N.V <= cos(kProbeViewDegrees[i + 1]).
  int lo = 0, hi = 0;
  for (std::size_t i = 1; i < kProbeViews; ++i) {
    const double c = std::cos(kProbeViewDegrees[i] * M_PI / 180);
    if (p.nv <= c - kBandMargin) ++lo;
    if (p.nv <= c + kBandMargin) ++hi;
  }
  for (int b = lo; b <= hi; ++b) {
    lane.bands[b] = true;
    if (d.cells[b] > 1) lane.radius = std::max(lane.radius, d.radii[b]);
  }
  return lane;
}

}  // namespace

long long nearTexelIterations(const NearTexel& t, int rows) {
  return 1 + testIterations(t.testCells) + 2 + static_cast<long long>(std::max(0, rows)) * (t.cells + 2);
}

long long drawIterations(const std::vector<NearTexel>& near, Cursor from, Cursor to) {
  long long total = kFarTexelIterations;  // the texel loop's exit pass
  const long long last = to.row > 0 ? to.texel : to.texel - 1;
  auto it = std::lower_bound(near.begin(), near.end(), from.texel,
                             [](const NearTexel& t, long long k) { return t.index < k; });
  for (long long k = from.texel; k <= last; ++k) {
    if (it == near.end() || it->index != k) {
      total += kFarTexelIterations;
      continue;
    }
    const int begin = k == from.texel ? from.row : 0;
    const int end = k == to.texel ? std::min(to.row, it->cells) : it->cells;
    total += nearTexelIterations(*it, end - begin);
    ++it;
  }
  return total;
}

Cursor advance(const std::vector<NearTexel>& near, Cursor from, Cursor end, long long budget) {
  long long left = budget - kFarTexelIterations;  // the texel loop's exit pass
  Cursor at = from;
  auto it =
      std::lower_bound(near.begin(), near.end(), at.texel, [](const NearTexel& t, long long k) { return t.index < k; });
  while (at.texel < end.texel) {
    const long long nextNear = it == near.end() ? std::numeric_limits<long long>::max() : it->index;
    const long long stop = std::min(nextNear, end.texel);
    if (at.texel < stop) {  // texels near no lane
      const long long take = std::min(stop - at.texel, std::max(0LL, left) / kFarTexelIterations);
      at.texel += take;
      left -= take * kFarTexelIterations;
      if (at.texel < stop) break;
      continue;
    }
    const NearTexel& t = *it;
    const long long full = nearTexelIterations(t, t.cells - at.row);
    if (full <= left) {
      left -= full;
      at = {at.texel + 1, 0};
      ++it;
      continue;
    }
    const long long rows = (left - 3 - testIterations(t.testCells)) / (t.cells + 2);
    if (rows >= 1) at.row += static_cast<int>(rows);
    break;
  }
  if (at == from && from.texel < end.texel) {  // a budget below one step: one step anyway
    if (it != near.end() && it->index == at.texel && at.row + 1 < it->cells)
      ++at.row;
    else
      at = {at.texel + 1, 0};
  }
  return at;
}

std::optional<ConvolutionDrawPlan> ConvolutionDrawPlan::build(const ConvolutionDefinition& d, const TexelList& list,
                                                              const std::vector<ShadingPixel>& pixels, int width,
                                                              int height, long long maxLaneTests) {
  ConvolutionDrawPlan plan;
  plan.blocksWide_ = (width + kLaneBlockWidth - 1) / kLaneBlockWidth;
  plan.blocksHigh_ = (height + kLaneBlockHeight - 1) / kLaneBlockHeight;
  const std::size_t blocks = static_cast<std::size_t>(plan.blocksWide_) * plan.blocksHigh_;
  plan.near_.resize(blocks);
  std::vector<std::vector<Lane>> lanes(blocks);
  for (const ShadingPixel& p : pixels) {
    Lane lane = laneOf(p, d);
    if (lane.radius >= 0) lanes[(p.y / kLaneBlockHeight) * plan.blocksWide_ + p.x / kLaneBlockWidth].push_back(lane);
  }
  double maxHalfAngle = 0;
  for (const ConvolutionTexel& t : list.texels)
    maxHalfAngle = std::max(maxHalfAngle, std::asin(std::min(1.0, static_cast<double>(t.sinHalfAngle))));
  // Most texels near each lane (a wide lobe radius): the bound's worst case is nearly the real cost
  // there, and the near lists would cost more to build than they save. A lane's share of the
  // sphere within its radius (+ the largest texel half-angle), averaged over the lanes.
  double share = 0;
  long long laneCount = 0;
  for (const auto& block : lanes)
    for (const Lane& l : block) {
      share += (1 - std::cos(std::min(M_PI, l.radius + maxHalfAngle + kRadiusMargin))) / 2;
      ++laneCount;
    }
  if (laneCount > 0 && share / static_cast<double>(laneCount) > kMaxNearShare) return std::nullopt;
  // Per block: the cap about its lanes' mean mirror direction that holds every texel some lane may
  // subdivide; first only counted, so a lobe too wide for the plan costs no lane tests.
  const DirectionBuckets buckets(list);
  struct Query {
    glm::dvec3 axis;
    double angle;
  };
  std::vector<Query> queries(blocks);
  long long tests = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    if (lanes[b].empty()) continue;
    glm::dvec3 sum(0);
    for (const Lane& l : lanes[b]) sum += l.mirror;
    const glm::dvec3 axis = glm::length(sum) > 1e-9 ? glm::normalize(sum) : lanes[b][0].mirror;
    double reach = 0;
    for (const Lane& l : lanes[b])
      reach = std::max(reach, std::acos(std::clamp(glm::dot(axis, l.mirror), -1.0, 1.0)) + l.radius);
    queries[b] = {axis, reach + maxHalfAngle + kRadiusMargin + 1e-9};
    long long candidates = 0;
    buckets.forEachNear(queries[b].axis, queries[b].angle,
                        [&](const std::vector<int>& m) { candidates += static_cast<long long>(m.size()); });
    tests += candidates * static_cast<long long>(lanes[b].size());
    if (tests > maxLaneTests) return std::nullopt;
  }
  // Per band: cos and sin of radius + margin, for cos(radius + margin + alpha) without a trig call.
  std::array<double, kProbeViews> cosR{}, sinR{}, reachR{};
  for (std::size_t b = 0; b < kProbeViews; ++b) {
    reachR[b] = d.radii[b] + kRadiusMargin;
    cosR[b] = std::cos(reachR[b]);
    sinR[b] = std::sin(reachR[b]);
  }
  for (std::size_t b = 0; b < blocks; ++b) {
    if (lanes[b].empty()) continue;
    std::vector<NearTexel>& near = plan.near_[b];
    buckets.forEachNear(queries[b].axis, queries[b].angle, [&](const std::vector<int>& members) {
      for (int k : members) {
        const ConvolutionTexel& t = list.texels[k];
        const glm::dvec3 c(t.world[0], t.world[1], t.world[2]);
        const double s = std::min(1.0, static_cast<double>(t.sinHalfAngle)), alpha = std::asin(s);
        const double ca = std::sqrt(1 - s * s);
        NearTexel n{k, 1, 0};
        for (const Lane& l : lanes[b]) {
          const double dot = glm::dot(c, l.mirror);
          for (std::size_t band = 0; band < kProbeViews; ++band) {
            if (!l.bands[band] || d.cells[band] <= 1) continue;
            // The shader: acos(dot(centre, mirror)) < radius + asin(sin alpha); here with the margin.
            const bool within = reachR[band] + alpha >= M_PI || dot > cosR[band] * ca - sinR[band] * s;
            if (!within) continue;
            n.cells = std::max(n.cells, d.cells[band]);
            if (d.floors[band] > 0) n.testCells = std::max(n.testCells, d.testCells[band]);
          }
        }
        if (n.cells > 1) near.push_back(n);
      }
    });
    std::sort(near.begin(), near.end(), [](const NearTexel& a, const NearTexel& c) { return a.index < c.index; });
  }
  return plan;
}

long long ConvolutionDrawPlan::nearCount() const {
  long long n = 0;
  for (const auto& b : near_) n += static_cast<long long>(b.size());
  return n;
}

void ConvolutionDrawPlan::startRange(long long begin, long long end) {
  at_.assign(near_.size(), Cursor{begin, 0});
  end_ = {end, 0};
}

bool ConvolutionDrawPlan::nextDraw(long long budget, std::vector<int>& cursors) {
  cursors.assign(4 * near_.size(), 0);
  bool any = false;
  for (std::size_t b = 0; b < near_.size(); ++b) {
    const Cursor from = at_[b];
    const Cursor to = from == end_ ? from : advance(near_[b], from, end_, budget);
    cursors[4 * b + 0] = static_cast<int>(from.texel);
    cursors[4 * b + 1] = from.row;
    cursors[4 * b + 2] = static_cast<int>(to.texel);
    cursors[4 * b + 3] = to.row;
    if (!(to == from)) {
      any = true;
      widest_ = std::max(widest_, (to.row > 0 ? to.texel + 1 : to.texel) - from.texel);
    }
    at_[b] = to;
  }
  return any;
}

}  // namespace ibl::render
