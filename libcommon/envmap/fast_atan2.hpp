#pragma once
// atan2 without the C library's cost, for the resamplers' inner loops, which
// call it twice per sub-sample. Polynomial of Abramowitz & Stegun 4.4.49 on
// [0, 1] with octant reduction: |error| <= 1e-7 rad, about 1/4000 of a texel of
// a 16k-wide lat-long map (tested against std::atan2).
#include <cmath>

namespace ibl {

inline double fastAtan2(double y, double x) {
  constexpr double kPi = 3.14159265358979323846;
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0.0) return 0.0;
  const double t = mn / mx, s = t * t;
  double r = 0.0028662257;
  r = r * s - 0.0161657367;
  r = r * s + 0.0429096138;
  r = r * s - 0.0752896400;
  r = r * s + 0.1065626393;
  r = r * s - 0.1420889944;
  r = r * s + 0.1999355085;
  r = r * s - 0.3333314528;
  r = t + t * s * r;
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

}  // namespace ibl
