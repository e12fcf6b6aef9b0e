#include "measured/merl_lookup.hpp"

#include <algorithm>
#include <cmath>

namespace ibl::measured {

namespace {
constexpr float kHalfPi = 1.57079632679489661923f;
constexpr float kPiF = 3.14159265358979323846f;

int clampIndex(float x, int n) {
  return std::clamp(static_cast<int>(x), 0, n - 1);
}
}  // namespace

std::optional<MerlCellIndex> merlCellOf(const std::array<float, 3>& l, const std::array<float, 3>& v) {
  if (l[2] <= 0.0f || v[2] <= 0.0f) return std::nullopt;
  float h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
  const float len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  for (float& c : h) c /= len;
  const float thetaH = std::acos(std::clamp(h[2], -1.0f, 1.0f));
  const float phiH = std::atan2(h[1], h[0]);
  const float ct = std::cos(thetaH), st = std::sin(thetaH), cp = std::cos(phiH), sp = std::sin(phiH);
  // D from L and from V (-D in x, y): halves of the differences, so that (V, L) finds the cell of (L, V).
  const float t[3] = {ct * cp, ct * sp, -st}, b[3] = {-sp, cp, 0.0f};
  const auto dot = [](const float* a, const std::array<float, 3>& w) {
    return a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
  };
  const float dx = 0.5f * (dot(t, l) - dot(t, v));
  const float dy = 0.5f * (dot(b, l) - dot(b, v));
  const float dz = 0.5f * (dot(h, l) + dot(h, v));
  const float thetaD = std::acos(std::clamp(dz, -1.0f, 1.0f));
  float phiD = std::atan2(dy, dx);
  if (phiD < 0.0f) phiD += kPiF;
  MerlCellIndex c;
  c.thetaH = clampIndex(std::sqrt(thetaH / kHalfPi) * kMerlThetaH, kMerlThetaH);
  c.thetaD = clampIndex(thetaD / kHalfPi * kMerlThetaD, kMerlThetaD);
  c.phiD = clampIndex(phiD / kPiF * kMerlPhiD, kMerlPhiD);
  return c;
}

std::array<float, 3> merlLookup(const MerlTable& table, const std::array<float, 3>& l, const std::array<float, 3>& v) {
  const auto c = merlCellOf(l, v);
  if (!c) return {0, 0, 0};
  const std::size_t k = merlCell(c->thetaH, c->thetaD, c->phiD) * 3;
  return {table.rgb[k], table.rgb[k + 1], table.rgb[k + 2]};
}

MerlAngles merlCellCentre(double i, double j, double k) {
  const double halfPi = 1.57079632679489661923;
  const double s = i / kMerlThetaH;
  return {s * s * halfPi, j / kMerlThetaD * halfPi, k / kMerlPhiD * 3.14159265358979323846};
}

void merlDirections(const MerlAngles& a, std::array<double, 3>& l, std::array<double, 3>& v) {
  const double ct = std::cos(a.thetaH), st = std::sin(a.thetaH);
  const double d[3] = {std::sin(a.thetaD) * std::cos(a.phiD), std::sin(a.thetaD) * std::sin(a.phiD),
                       std::cos(a.thetaD)};
  // Inverse of the rotation above with phi_h = 0: L = d.x t + d.y b + d.z H.
  const double t[3] = {ct, 0, -st}, b[3] = {0, 1, 0}, h[3] = {st, 0, ct};
  for (int c = 0; c < 3; ++c) l[c] = d[0] * t[c] + d[1] * b[c] + d[2] * h[c];
  for (int c = 0; c < 3; ++c) v[c] = 2 * d[2] * h[c] - l[c];
}

}  // namespace ibl::measured
