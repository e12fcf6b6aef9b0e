#include "envmap/latlong_to_cube.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/limits.hpp"
#include "core/parallel.hpp"
#include "envmap/fast_atan2.hpp"
#include "envmap/latlong.hpp"
#include "envmap/latlong_to_cube_box.hpp"

namespace ibl {

namespace {

constexpr double kPi = latlong::kPi;
constexpr int kMaxChannels = 4;

// A point of the theta axis with its cosine and sine, so interval ends computed
// from geometry need no extra trigonometry, and the source row segment holding it
// (MeridianIntegrator::locate), found once for all the texels that share the point.
struct ThetaPoint {
  double theta, cos, sin;
  int segment = 0;
};

// Integrates the bilinear reconstruction of a lat-long map along meridians.
class MeridianIntegrator {
 public:
  explicit MeridianIntegrator(const Image& image)
      : image_(image),
        W_(image.width),
        H_(image.height),
        C_(image.channels),
        rowFloats_(static_cast<std::size_t>(W_) * C_),
        dTheta_(kPi / H_),
        invDTheta_(H_ / kPi) {
    rows_.resize(H_);
    for (int j = 0; j < H_; ++j) {
      const double t = (j + 0.5) * dTheta_;
      rows_[j] = {t, std::cos(t), std::sin(t), j};
    }
  }

  ThetaPoint locate(ThetaPoint p) const {
    p.segment = segmentOf(p.theta);
    return p;
  }

  // One source-row segment of a span: the integral over it is w0 g(r0) + w1 g(r1).
  struct Segment {
    int r0, r1;
    double w0, w1;
  };

  // The segments of weight * integral over [a, b] of g(theta) sin(theta) d(theta),
  // where g is linear in theta between row centres; a and b come from locate().
  // They depend on theta alone, so every column blend (every face and quarter
  // turn that shares the span) reuses them: apply() adds one blend's share.
  void segments(const ThetaPoint& a, const ThetaPoint& b, double weight, std::vector<Segment>& out) const {
    out.clear();
    ThetaPoint lo = a;
    for (int k = a.segment, kEnd = b.segment; k <= kEnd; ++k) {
      const ThetaPoint hi = k == kEnd ? b : rows_[k + 1];
      const int r0 = std::max(k, 0), r1 = std::min(k + 1, H_ - 1);
      const double dcos = lo.cos - hi.cos;
      // Linear in theta from row r0's centre: g = g0 + (g1 - g0) (theta - theta_r0) / dTheta.
      // The antiderivative of (theta - c) sin(theta) is sin(theta) - (theta - c) cos(theta).
      const double c = rows_[r0].theta;
      const double moment =
          r0 != r1 ? ((hi.sin - (hi.theta - c) * hi.cos) - (lo.sin - (lo.theta - c) * lo.cos)) * invDTheta_ : 0.0;
      out.push_back({r0, r1, weight * (dcos - moment), weight * moment});
      lo = hi;
    }
  }

  // acc += the segments' integral of g blending columns c0 and c1 with factor t.
  void apply(const std::vector<Segment>& segments, int c0, int c1, double t, double* acc) const {
    switch (C_) {  // a fixed channel count lets the compiler unroll the innermost loop
      case 1:
        return applyChannels<1>(segments, c0, c1, t, acc);
      case 2:
        return applyChannels<2>(segments, c0, c1, t, acc);
      case 3:
        return applyChannels<3>(segments, c0, c1, t, acc);
      default:
        return applyChannels<4>(segments, c0, c1, t, acc);
    }
  }

 private:
  template <int C>
  void applyChannels(const std::vector<Segment>& segments, int c0, int c1, double t, double* acc) const {
    const std::size_t x0 = static_cast<std::size_t>(c0) * C, x1 = static_cast<std::size_t>(c1) * C;
    for (const Segment& s : segments) {
      // g0 and g1 blend two columns: one weight per corner pixel.
      const double w00 = s.w0 * (1.0 - t), w10 = s.w0 * t, w01 = s.w1 * (1.0 - t), w11 = s.w1 * t;
      const float* row0 = &image_.pixels[static_cast<std::size_t>(s.r0) * rowFloats_];
      const float* row1 = &image_.pixels[static_cast<std::size_t>(s.r1) * rowFloats_];
      for (int ch = 0; ch < C; ++ch)
        acc[ch] += w00 * row0[x0 + ch] + w10 * row0[x1 + ch] + w01 * row1[x0 + ch] + w11 * row1[x1 + ch];
    }
  }

  // Segment k spans [theta of row k, theta of row k+1]; -1 and H-1 are the
  // clamped caps [0, row 0] and [row H-1, pi].
  int segmentOf(double theta) const {
    return std::clamp(static_cast<int>(std::floor(theta * invDTheta_ - 0.5)), -1, H_ - 1);
  }

  const Image& image_;
  int W_, H_, C_;
  std::size_t rowFloats_;
  double dTheta_, invDTheta_;
  std::vector<ThetaPoint> rows_;
};

// A face's plane: p(a, b) = origin + a ea + b eb (faceDirection is linear in a, b).
struct FacePlane {
  glm::dvec3 origin, ea, eb;
  explicit FacePlane(int face)
      : origin(cube::faceDirection(face, 0, 0)),
        ea(cube::faceDirection(face, 1, 0) - origin),
        eb(cube::faceDirection(face, 0, 1) - origin) {}
  glm::dvec3 at(double a, double b) const { return origin + a * ea + b * eb; }
};

// Exact atan2 here, not fastAtan2: the closed-form integral mixes theta with
// its cosine and sine, and a 1e-7 rad error in theta alone, times the steep
// slope next to a bright texel, made values overshoot or go negative.
ThetaPoint thetaOf(const glm::dvec3& p) {
  const double horizontal = std::sqrt(p.x * p.x + p.z * p.z), len = std::sqrt(horizontal * horizontal + p.y * p.y);
  return {std::atan2(horizontal, p.y), p.y / len, horizontal / len};
}

double phiOf(const glm::dvec3& p) {
  return fastAtan2(-p.x, p.z);
}

double wrapPi(double x) {
  while (x > kPi) x -= 2 * kPi;
  while (x <= -kPi) x += 2 * kPi;
  return x;
}

// The meridian half-plane at phi cut by the texel [a0,a1] x [b0,b1] of a face:
// a segment of the face plane, returned as its end points' thetas (false if empty).
bool meridianSpan(const FacePlane& plane, double a0, double a1, double b0, double b1, double phi, ThetaPoint& lo,
                  ThetaPoint& hi) {
  const glm::dvec3 n(std::cos(phi), 0.0, std::sin(phi));   // normal of the meridian plane
  const glm::dvec3 m(-std::sin(phi), 0.0, std::cos(phi));  // its horizontal direction
  const double ga = glm::dot(n, plane.ea), gb = glm::dot(n, plane.eb), g0 = glm::dot(n, plane.origin);
  // The line ga a + gb b + g0 = 0, parametrised along its longer axis.
  double s0, s1;
  glm::dvec2 base, dir;
  if (std::abs(ga) >= std::abs(gb)) {
    if (ga == 0.0) return false;
    base = {-g0 / ga, 0.0};
    dir = {-gb / ga, 1.0};
    s0 = b0, s1 = b1;
  } else {
    base = {0.0, -g0 / gb};
    dir = {1.0, -ga / gb};
    s0 = a0, s1 = a1;
  }
  // Clip to the texel in the other coordinate, then to the half-plane m . p >= 0.
  auto clip = [&](double origin, double slope, double lo, double hi) {
    if (slope == 0.0) {
      if (origin < lo || origin > hi) s1 = s0 - 1.0;
      return;
    }
    double t0 = (lo - origin) / slope, t1 = (hi - origin) / slope;
    if (t0 > t1) std::swap(t0, t1);
    s0 = std::max(s0, t0), s1 = std::min(s1, t1);
  };
  if (std::abs(ga) >= std::abs(gb))
    clip(base.x, dir.x, a0, a1);
  else
    clip(base.y, dir.y, b0, b1);
  const double h0 = glm::dot(m, plane.at(base.x, base.y));
  const double h1 = glm::dot(m, plane.ea * dir.x + plane.eb * dir.y);
  if (h1 == 0.0) {
    if (h0 < 0.0) return false;
  } else if (h1 > 0.0) {
    s0 = std::max(s0, -h0 / h1);
  } else {
    s1 = std::min(s1, -h0 / h1);
  }
  if (!(s1 > s0)) return false;
  lo = thetaOf(plane.at(base.x + s0 * dir.x, base.y + s0 * dir.y));
  hi = thetaOf(plane.at(base.x + s1 * dir.x, base.y + s1 * dir.y));
  if (lo.theta > hi.theta) std::swap(lo, hi);
  return true;
}

}  // namespace

int defaultFaceSize(int latlongWidth) {
  const int minimum = static_cast<int>(std::ceil(latlongWidth / kPi - 1e-9));
  return std::max(8, (minimum + 7) / 8 * 8);
}

namespace {

// Spans of phi between `breaks` (sorted, clipped to [start, end]) as (midpoint, half width).
template <typename Body>
void forEachSpan(std::vector<double>& breaks, double start, double end, Body&& body) {
  breaks.push_back(start);
  breaks.push_back(end);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double p0 = std::max(breaks[k], start), p1 = std::min(breaks[k + 1], end);
    if (p1 > p0) body(0.5 * (p0 + p1), 0.5 * (p1 - p0));
  }
}

// Column-centre phis inside (start, end): where the reconstruction's slope in phi
// changes. Counted by an integer, so rounding never stalls the walk.
void addColumnCentres(std::vector<double>& breaks, double start, double end, double dPhi) {
  for (double m = std::floor(start / dPhi - 0.5) + 1.0; (m + 0.5) * dPhi < end; m += 1.0)
    breaks.push_back((m + 0.5) * dPhi);
}

struct ColumnBlend {
  int c0, c1;
  double t;
};
ColumnBlend blendAt(double phi, double dPhi, int W) {
  const double x = phi / dPhi - 0.5, fx = std::floor(x);
  int c0 = static_cast<int>(fx) % W;
  if (c0 < 0) c0 += W;
  return {c0, c0 + 1 == W ? 0 : c0 + 1, x - fx};
}

// One quadrature node on a meridian: its phi, weight, and the theta span cut by a texel.
struct MeridianNode {
  double phi, weight;
  ThetaPoint lo, hi;
  ThetaPoint mirroredLo, mirroredHi;  // the span reflected to -Y (theta -> pi - theta)
};

// Per-thread buffers, reused across tasks.
struct Scratch {
  std::vector<double> breaks;
  std::vector<MeridianNode> nodes;
  std::vector<ThetaPoint> edges;
  std::vector<MeridianIntegrator::Segment> segments, mirroredSegments;
  std::array<std::vector<double>, 4> acc;  // one per face or turn sharing the nodes
  std::vector<double> area;
};

struct Conversion {
  const Image& source;
  CubeMap& cube;
  MeridianIntegrator integrator;
  double dPhi;

  // Column i of a side face (+-X, +-Z): texel columns there are bounded by
  // meridians, so every texel of the column shares the same phi nodes, and each
  // meridian is the face line a = const, cut by the row edges b_j. Fills
  // `nodes` (phi, weight) and, per node, the F + 1 row edges' thetas.
  void sideNodes(int face, int i, Scratch& s) const {
    const int F = cube.faceSize;
    const FacePlane plane(face);
    const double a0 = 2.0 * i / F - 1.0, a1 = 2.0 * (i + 1) / F - 1.0;
    const double centre = phiOf(plane.at(0.5 * (a0 + a1), 0.0));
    const double d0 = wrapPi(phiOf(plane.at(a0, 0.0)) - centre), d1 = wrapPi(phiOf(plane.at(a1, 0.0)) - centre);
    const double start = centre + std::min(d0, d1), end = centre + std::max(d0, d1);
    s.breaks.clear();
    s.nodes.clear();
    s.edges.clear();
    addColumnCentres(s.breaks, start, end, dPhi);
    forEachSpan(s.breaks, start, end, [&](double phi, double half) {
      const glm::dvec3 n(std::cos(phi), 0.0, std::sin(phi));
      const double a = -glm::dot(n, plane.origin) / glm::dot(n, plane.ea);
      s.nodes.push_back({phi, 2.0 * half, {}, {}, {}, {}});
      for (int jb = 0; jb <= F; ++jb) s.edges.push_back(integrator.locate(thetaOf(plane.at(a, 2.0 * jb / F - 1.0))));
    });
  }

  // Integrates column i of `count` side faces from the same nodes, face k's turned
  // by quarterTurns[k] x 90 degrees about +Y. The theta segments of a node and
  // texel are computed once for all of them.
  void applySides(const int* faces, const int* quarterTurns, int count, int i, Scratch& s) const {
    const int F = cube.faceSize, C = cube.channels;
    for (int f = 0; f < count; ++f) s.acc[f].assign(static_cast<std::size_t>(F) * C, 0.0);
    s.area.assign(F, 0.0);
    for (std::size_t k = 0; k < s.nodes.size(); ++k) {
      ColumnBlend blends[4];
      for (int f = 0; f < count; ++f)
        blends[f] = blendAt(s.nodes[k].phi + quarterTurns[f] * 0.5 * kPi, dPhi, source.width);
      const double weight = s.nodes[k].weight;
      const ThetaPoint* edges = &s.edges[k * (F + 1)];
      for (int j = 0; j < F; ++j) {
        const bool down = edges[j].theta <= edges[j + 1].theta;
        const ThetaPoint& lo = down ? edges[j] : edges[j + 1];
        const ThetaPoint& hi = down ? edges[j + 1] : edges[j];
        integrator.segments(lo, hi, weight, s.segments);
        for (int f = 0; f < count; ++f)
          integrator.apply(s.segments, blends[f].c0, blends[f].c1, blends[f].t,
                           &s.acc[f][static_cast<std::size_t>(j) * C]);
        s.area[j] += weight * (lo.cos - hi.cos);
      }
    }
    for (int f = 0; f < count; ++f)
      for (int j = 0; j < F; ++j) {
        float* dst = cube.texel(faces[f], i, j);
        for (int c = 0; c < C; ++c)
          dst[c] =
              s.area[j] > 0.0 ? static_cast<float>(s.acc[f][static_cast<std::size_t>(j) * C + c] / s.area[j]) : 0.0f;
      }
  }

  // Column i of the four side faces. -X, -Z and +X are +Z turned by one, two and
  // three quarter turns about +Y (phi + k pi/2, theta unchanged), a whole number
  // of columns when W is a multiple of 4: they share +Z's nodes.
  void sideColumns(int i, Scratch& s) const {
    static constexpr int kTurnOrder[4] = {4, 1, 5, 0};  // +Z, -X, -Z, +X
    static constexpr int kTurns[4] = {0, 1, 2, 3}, kNoTurn[1] = {0};
    if (source.width % 4 == 0) {
      sideNodes(kTurnOrder[0], i, s);
      applySides(kTurnOrder, kTurns, 4, i, s);
    } else {
      for (int r = 0; r < 4; ++r) {
        sideNodes(kTurnOrder[r], i, s);
        applySides(&kTurnOrder[r], kNoTurn, 1, i, s);
      }
    }
  }

  // A texel of the +Y face: meridians are rays from the face centre and cross
  // texel edges obliquely, so spans also break at the corners' phis (where the
  // ray's exit edge changes), with one (midpoint) node each. Two Gauss-Legendre
  // nodes per span kept the energy within ~2e-6 instead of ~2e-4 on Blender's
  // HDRIs (the issue asks 2e-3) but made the conversion ~40% slower.
  void polarNodes(int i, int j, Scratch& s) const {
    std::vector<double>& breaks = s.breaks;
    std::vector<MeridianNode>& nodes = s.nodes;
    const int F = cube.faceSize;
    const FacePlane plane(2);
    const double a0 = 2.0 * i / F - 1.0, a1 = 2.0 * (i + 1) / F - 1.0;
    const double b0 = 2.0 * j / F - 1.0, b1 = 2.0 * (j + 1) / F - 1.0;
    const std::pair<double, double> corners[] = {{a0, b0}, {a1, b0}, {a0, b1}, {a1, b1}};
    breaks.clear();
    nodes.clear();
    double start, end;
    if (a0 < 0.0 && a1 > 0.0 && b0 < 0.0 && b1 > 0.0) {  // holds the pole: every phi
      start = 0.0, end = 2.0 * kPi;
      for (const auto& [a, b] : corners) {
        const double phi = phiOf(plane.at(a, b));
        breaks.push_back(phi < 0.0 ? phi + 2.0 * kPi : phi);
      }
    } else {
      const double centre = phiOf(plane.at(0.5 * (a0 + a1), 0.5 * (b0 + b1)));
      double lo = 0.0, hi = 0.0;
      for (const auto& [a, b] : corners) {
        if (a == 0.0 && b == 0.0) continue;  // the pole: no phi of its own
        const double delta = wrapPi(phiOf(plane.at(a, b)) - centre);
        lo = std::min(lo, delta), hi = std::max(hi, delta);
        breaks.push_back(centre + delta);
      }
      start = centre + lo, end = centre + hi;
    }
    addColumnCentres(breaks, start, end, dPhi);
    forEachSpan(breaks, start, end, [&](double mid, double half) {
      MeridianNode n{mid, 2.0 * half, {}, {}, {}, {}};
      if (!meridianSpan(plane, a0, a1, b0, b1, n.phi, n.lo, n.hi)) return;
      n.mirroredLo = integrator.locate({kPi - n.hi.theta, -n.hi.cos, n.hi.sin});
      n.mirroredHi = integrator.locate({kPi - n.lo.theta, -n.lo.cos, n.lo.sin});
      n.lo = integrator.locate(n.lo);
      n.hi = integrator.locate(n.hi);
      nodes.push_back(n);
    });
  }

  // Integrates the polar texels of an orbit from +Y's nodes: member r is +Y's
  // texel orbit[r] with the nodes turned by r x 90 degrees about the pole
  // (phi + r pi/2), and -Y's texel (orbit[r].i, F-1-orbit[r].j) with them also
  // mirrored (theta -> pi - theta). Each node's segments are computed once for all.
  void applyPolar(const int (*orbit)[2], int members, Scratch& s) const {
    const int F = cube.faceSize, C = cube.channels;
    double acc[2][4][kMaxChannels] = {};
    double area[2] = {0.0, 0.0};
    for (const MeridianNode& n : s.nodes) {
      integrator.segments(n.lo, n.hi, n.weight, s.segments);
      integrator.segments(n.mirroredLo, n.mirroredHi, n.weight, s.mirroredSegments);
      for (int r = 0; r < members; ++r) {
        const ColumnBlend blend = blendAt(n.phi + r * 0.5 * kPi, dPhi, source.width);
        integrator.apply(s.segments, blend.c0, blend.c1, blend.t, acc[0][r]);
        integrator.apply(s.mirroredSegments, blend.c0, blend.c1, blend.t, acc[1][r]);
      }
      area[0] += n.weight * (n.lo.cos - n.hi.cos);
      area[1] += n.weight * (n.mirroredLo.cos - n.mirroredHi.cos);
    }
    for (int r = 0; r < members; ++r)
      for (int m = 0; m < 2; ++m) {
        float* dst = m == 0 ? cube.texel(2, orbit[r][0], orbit[r][1]) : cube.texel(3, orbit[r][0], F - 1 - orbit[r][1]);
        for (int c = 0; c < C; ++c) dst[c] = area[m] > 0.0 ? static_cast<float>(acc[m][r][c] / area[m]) : 0.0f;
      }
  }

  // Row j of the polar faces. Both faces, and the four quarter turns of each,
  // share one set of nodes: -Y's texel (i, F-1-j) mirrors +Y's (i, j) in theta,
  // and turning +Y's texel (i, j) to (F-1-j, i) adds pi/2 to every phi, a whole
  // number of columns when W is a multiple of 4 (so spans still break at column
  // centres). Each orbit of four texels is computed once, from its first member.
  void polarRow(int j, Scratch& s) const {
    const int F = cube.faceSize;
    const bool turns = source.width % 4 == 0;
    for (int i = 0; i < F; ++i) {
      int orbit[4][2] = {{i, j}, {F - 1 - j, i}, {F - 1 - i, F - 1 - j}, {j, F - 1 - i}};
      const int members = !turns ? 1 : (orbit[1][0] == i && orbit[1][1] == j) ? 1 : 4;
      bool first = true;
      for (int r = 1; r < members; ++r) first = first && (orbit[r][1] * F + orbit[r][0] > j * F + i);
      if (!first) continue;
      polarNodes(i, j, s);
      applyPolar(orbit, members, s);
    }
  }
};

}  // namespace

CubeMap latlongToCube(const Image& rgb, int faceSize, int threads, Reconstruction reconstruction) {
  if (reconstruction == Reconstruction::Box) {
    CubeMap cube = latlongToCubeBox(rgb, faceSize, threads);
    cube.reconstruction = Reconstruction::Box;
    return cube;
  }
  const int F = faceSize;
  limits::check(limits::kFaceSize, static_cast<std::uint64_t>(std::max(F, 0)), "face size " + std::to_string(F));
  CubeMap cube(F, rgb.channels);
  const Conversion conversion{rgb, cube, MeridianIntegrator(rgb), 2.0 * kPi / rgb.width};
  // Tasks: column i of the side faces, or row j of the polar faces (each a few
  // faces at once, sharing their geometry).
  parallelFor(static_cast<std::size_t>(2) * F, threads, [&](std::size_t begin, std::size_t end) {
    Scratch scratch;
    for (std::size_t task = begin; task < end; ++task) {
      const int index = static_cast<int>(task % F);
      if (task < static_cast<std::size_t>(F))
        conversion.sideColumns(index, scratch);
      else
        conversion.polarRow(index, scratch);
    }
  });
  return cube;
}

}  // namespace ibl
