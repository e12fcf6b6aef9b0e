#include "envmap/latlong_to_cube_box.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/limits.hpp"
#include "core/parallel.hpp"
#include "envmap/latlong.hpp"

namespace ibl {

namespace {

constexpr double kPi = latlong::kPi;
constexpr int kMaxChannels = 4;

// phi of a direction in [0, 2 pi) (docs/conventions.md).
double phiOf(const glm::dvec3& p) {
  const double phi = std::atan2(-p.x, p.z);
  return phi < 0.0 ? phi + 2.0 * kPi : phi;
}

double thetaOf(const glm::dvec3& p) {
  return std::atan2(std::sqrt(p.x * p.x + p.z * p.z), p.y);
}

// A piece of a footprint's edge inside one lat-long cell: its change of phi and
// the integral of u d(phi) along it.
struct Piece {
  int column, row;
  double dPhi, poleArea;
};

// Per-thread buffers, reused across texels.
struct Scratch {
  std::vector<double> breaks;
  std::vector<glm::dvec3> points;
  std::vector<Piece> pieces;
  std::vector<double> prefix;
};

class BoxIntegrator {
 public:
  explicit BoxIntegrator(const Image& image)
      : image_(image),
        W_(image.width),
        H_(image.height),
        C_(image.channels),
        dPhi_(2.0 * kPi / W_),
        dTheta_(kPi / H_),
        u_(H_ + 1),
        rowDepth_(H_) {
    // u = 1 - cos(theta) and the rows' depths in u, without cancellation near the pole.
    for (int k = 0; k <= H_; ++k) {
      const double s = std::sin(0.5 * k * dTheta_);
      u_[k] = 2.0 * s * s;
    }
    for (int k = 0; k < H_; ++k) rowDepth_[k] = 2.0 * std::sin(0.5 * dTheta_) * std::sin((k + 0.5) * dTheta_);
  }

  // Appends the pieces of the great-circle arc from p1 to p2 (unit vectors, less
  // than pi apart, not through a pole), split at every column meridian and row
  // latitude it crosses.
  void addEdge(const glm::dvec3& p1, const glm::dvec3& p2, Scratch& s) const {
    const double cosS = glm::dot(p1, p2);
    glm::dvec3 q = p2 - cosS * p1;
    const double sinS = glm::length(q);
    q /= sinS;
    const double S = std::atan2(sinS, cosS);
    auto at = [&](double t) { return std::cos(t) * p1 + std::sin(t) * q; };
    auto onArc = [&](double t) {  // t wrapped into [0, 2 pi) lies on the arc
      t = std::fmod(t, 2.0 * kPi);
      if (t < 0.0) t += 2.0 * kPi;
      return t <= S;
    };
    std::vector<double>& breaks = s.breaks;
    breaks.assign({0.0, S});

    // Columns: phi is monotonic along the arc, so each meridian between its ends
    // is crossed once; the great circle meets the meridian's plane at t and t + pi.
    const double x1 = phiOf(p1) / dPhi_;
    const double dx = std::atan2(p1.x * p2.z - p1.z * p2.x, p1.x * p2.x + p1.z * p2.z) / dPhi_;
    const double xLo = std::min(x1, x1 + dx), xHi = std::max(x1, x1 + dx);
    for (double m = std::floor(xLo) + 1.0; m < xHi; m += 1.0) {
      const double phi = m * dPhi_;
      const glm::dvec3 n(std::cos(phi), 0.0, std::sin(phi));
      double t = std::atan2(-glm::dot(p1, n), glm::dot(q, n));
      if (t < 0.0) t += kPi;
      breaks.push_back(std::clamp(t, 0.0, S));
    }

    // Rows: y(t) = A cos(t - t0) along the great circle.
    const double A = std::hypot(p1.y, q.y);
    if (A > 0.0) {
      const double t0 = std::atan2(q.y, p1.y);
      double yMax = std::max(p1.y, p2.y), yMin = std::min(p1.y, p2.y);
      if (onArc(t0)) yMax = A;
      if (onArc(t0 + kPi)) yMin = -A;
      const int kLo = std::max(1, static_cast<int>(std::floor(std::acos(std::clamp(yMax, -1.0, 1.0)) / dTheta_)));
      const int kHi = std::min(H_ - 1, static_cast<int>(std::ceil(std::acos(std::clamp(yMin, -1.0, 1.0)) / dTheta_)));
      for (int k = kLo; k <= kHi; ++k) {
        const double c = (1.0 - u_[k]) / A;
        if (!(std::abs(c) < 1.0)) continue;
        const double d = std::acos(c);
        for (double t : {t0 - d, t0 + d}) {
          t = std::fmod(t, 2.0 * kPi);
          if (t < 0.0) t += 2.0 * kPi;
          if (t > 0.0 && t < S) breaks.push_back(t);
        }
      }
    }

    std::sort(breaks.begin(), breaks.end());
    s.points.resize(breaks.size());
    for (std::size_t b = 0; b < breaks.size(); ++b) s.points[b] = at(breaks[b]);
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      if (!(breaks[b + 1] > breaks[b])) continue;
      const glm::dvec3 &pa = s.points[b], &pb = s.points[b + 1];
      const glm::dvec3 mid = pa + pb;  // a direction inside the piece (pieces are shorter than pi)
      const int column = std::min(W_ - 1, static_cast<int>(phiOf(mid) / dPhi_));
      const int row = std::clamp(static_cast<int>(thetaOf(mid) / dTheta_), 0, H_ - 1);
      const double cross = pa.x * pb.z - pa.z * pb.x;
      const double dPhi = std::atan2(cross, pa.x * pb.x + pa.z * pb.z);
      // The triangle (pole, pa, pb), signed as d(phi): Van Oosterom and Strackee's formula.
      const double poleArea = 2.0 * std::atan2(cross, 1.0 + pa.y + pb.y + glm::dot(pa, pb));
      s.pieces.push_back({column, row, dPhi, poleArea});
    }
  }

  // Sorts the pieces by column, for integrate().
  static void sortPieces(Scratch& s) {
    std::sort(s.pieces.begin(), s.pieces.end(), [](const Piece& a, const Piece& b) { return a.column < b.column; });
  }

  // The loop integral of the (sorted) pieces: out = the map's mean over the footprint.
  // Each column's Q is counted from the top of the highest row the footprint
  // reaches in it (a constant per column changes nothing around a loop that does
  // not wind about the pole), from the pole itself when the footprint touches it.
  // The map is read `turns` quarter turns further in phi (columns + turns W/4)
  // and, when flipped, bottom-up: the same pieces then serve the footprint turned
  // about +Y, or mirrored to -Y (theta -> pi - theta).
  void integrate(Scratch& s, bool touchesPole, int turns, bool flipped, float* out) const {
    const std::vector<Piece>& pieces = s.pieces;
    const int offset = turns * (W_ / 4);
    double acc[kMaxChannels] = {};
    double area = 0.0;
    for (std::size_t first = 0; first < pieces.size();) {
      const int column = (pieces[first].column + offset) % W_;
      std::size_t last = first;
      int kMin = pieces[first].row, kMax = pieces[first].row;
      for (; last < pieces.size() && pieces[last].column == pieces[first].column; ++last)
        kMin = std::min(kMin, pieces[last].row), kMax = std::max(kMax, pieces[last].row);
      if (touchesPole) kMin = 0;
      // prefix[(k - kMin) C + ch]: Q at the top of row k, from the top of row kMin.
      s.prefix.assign(static_cast<std::size_t>(kMax - kMin + 1) * C_, 0.0);
      for (int k = kMin; k < kMax; ++k) {
        const float* v = value(column, k, flipped);
        for (int ch = 0; ch < C_; ++ch)
          s.prefix[static_cast<std::size_t>(k + 1 - kMin) * C_ + ch] =
              s.prefix[static_cast<std::size_t>(k - kMin) * C_ + ch] + v[ch] * rowDepth_[k];
      }
      for (std::size_t p = first; p < last; ++p) {
        const Piece& piece = pieces[p];
        const float* v = value(column, piece.row, flipped);
        const double* q = &s.prefix[static_cast<std::size_t>(piece.row - kMin) * C_];
        for (int ch = 0; ch < C_; ++ch)
          acc[ch] += (q[ch] - v[ch] * u_[piece.row]) * piece.dPhi + v[ch] * piece.poleArea;
        area += piece.poleArea;
      }
      first = last;
    }
    for (int ch = 0; ch < C_; ++ch) out[ch] = area != 0.0 ? static_cast<float>(acc[ch] / area) : 0.0f;
  }

 private:
  const float* value(int column, int row, bool flipped) const {
    const int j = flipped ? H_ - 1 - row : row;
    return &image_.pixels[(static_cast<std::size_t>(j) * W_ + column) * C_];
  }

  const Image& image_;
  int W_, H_, C_;
  double dPhi_, dTheta_;
  std::vector<double> u_, rowDepth_;
};

// The pieces of the footprint of texel (i, j) of `face` (+-X, +Y or +-Z), sorted.
// Returns whether the footprint touches the pole.
bool footprintPieces(const BoxIntegrator& integrator, int face, int i, int j, int F, Scratch& s) {
  const bool polar = face == 2;
  const double a0 = 2.0 * i / F - 1.0, a1 = 2.0 * (i + 1) / F - 1.0;
  const double b0 = 2.0 * j / F - 1.0, b1 = 2.0 * (j + 1) / F - 1.0;
  const glm::dvec3 corners[4] = {
      glm::normalize(cube::faceDirection(face, a0, b0)), glm::normalize(cube::faceDirection(face, a1, b0)),
      glm::normalize(cube::faceDirection(face, a1, b1)), glm::normalize(cube::faceDirection(face, a0, b1))};
  // Edges 1 and 3 keep a constant: meridians on the side faces, and on +Y where a = 0;
  // edges 0 and 2 keep b constant: a meridian on +Y where b = 0.
  const bool meridian[4] = {polar && b0 == 0.0, !polar || a1 == 0.0, polar && b1 == 0.0, !polar || a0 == 0.0};
  s.pieces.clear();
  for (int e = 0; e < 4; ++e)
    if (!meridian[e]) integrator.addEdge(corners[e], corners[(e + 1) % 4], s);
  BoxIntegrator::sortPieces(s);
  return polar && a0 <= 0.0 && a1 >= 0.0 && b0 <= 0.0 && b1 >= 0.0;
}

// Row j of the side faces. -X, -Z and +X are +Z turned by one, two and three
// quarter turns about +Y (phi + k pi/2, theta unchanged), a whole number of
// columns when W is a multiple of 4: then they share +Z's pieces.
void sideRow(const BoxIntegrator& integrator, int j, int W, CubeMap& cube, Scratch& s) {
  static constexpr int kTurnOrder[4] = {4, 1, 5, 0};  // +Z, -X, -Z, +X
  const int F = cube.faceSize;
  for (int i = 0; i < F; ++i) {
    if (W % 4 == 0) {
      footprintPieces(integrator, kTurnOrder[0], i, j, F, s);
      for (int r = 0; r < 4; ++r) integrator.integrate(s, false, r, false, cube.texel(kTurnOrder[r], i, j));
    } else {
      for (int face : kTurnOrder) {
        footprintPieces(integrator, face, i, j, F, s);
        integrator.integrate(s, false, 0, false, cube.texel(face, i, j));
      }
    }
  }
}

// Row j of the polar faces. -Y's texel (i, F-1-j) is +Y's (i, j) mirrored
// (theta -> pi - theta: the map read bottom-up), so the only pole a footprint
// touches is +Y's; and turning +Y's texel (i, j) to (F-1-j, i) adds pi/2 to
// every phi. Each orbit of four turns is computed once, from its first member,
// when W is a multiple of 4.
void polarRow(const BoxIntegrator& integrator, int j, int W, CubeMap& cube, Scratch& s) {
  const int F = cube.faceSize;
  const bool turns = W % 4 == 0;
  for (int i = 0; i < F; ++i) {
    const int orbit[4][2] = {{i, j}, {F - 1 - j, i}, {F - 1 - i, F - 1 - j}, {j, F - 1 - i}};
    const int members = !turns ? 1 : (orbit[1][0] == i && orbit[1][1] == j) ? 1 : 4;
    bool first = true;
    for (int r = 1; r < members; ++r) first = first && (orbit[r][1] * F + orbit[r][0] > j * F + i);
    if (!first) continue;
    const bool touchesPole = footprintPieces(integrator, 2, i, j, F, s);
    for (int r = 0; r < members; ++r) {
      integrator.integrate(s, touchesPole, r, false, cube.texel(2, orbit[r][0], orbit[r][1]));
      integrator.integrate(s, touchesPole, r, true, cube.texel(3, orbit[r][0], F - 1 - orbit[r][1]));
    }
  }
}

}  // namespace

CubeMap latlongToCubeBox(const Image& rgb, int faceSize, int threads) {
  const int F = faceSize;
  limits::check(limits::kFaceSize, static_cast<std::uint64_t>(std::max(F, 0)), "face size " + std::to_string(F));
  CubeMap cube(F, rgb.channels);
  const BoxIntegrator integrator(rgb);
  // Tasks: row j of the side faces (even tasks) or of the polar faces (odd ones),
  // each a few texels at once sharing their pieces; interleaved, because
  // parallelFor hands each thread a contiguous range and a side row costs more.
  parallelFor(static_cast<std::size_t>(2) * F, threads, [&](std::size_t begin, std::size_t end) {
    Scratch scratch;
    for (std::size_t task = begin; task < end; ++task) {
      const int j = static_cast<int>(task / 2);
      if (task % 2 == 0)
        sideRow(integrator, j, rgb.width, cube, scratch);
      else
        polarRow(integrator, j, rgb.width, cube, scratch);
    }
  });
  return cube;
}

}  // namespace ibl
