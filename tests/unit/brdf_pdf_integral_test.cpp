// The adaptive integral of a pdf over --check's bins (brdf/pdf_integral.hpp), on
// the CPU with a pdf whose integral is known: a lobe far narrower than its bin
// is resolved, one that falls between the first quadrature points is found
// through pilot samples, and unitFloatDirection is closer to unit length than
// plain rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "brdf/pdf_integral.hpp"

using namespace ibl::brdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A normalised Gaussian in (theta, phi) around (t0, p0), widths st, sp (small:
// flat-sky approximation, solid angle ~ sin(t0) dtheta dphi).
struct Lobe {
  double t0, p0, st, sp;
  float operator()(const FloatDirection& d) const {
    const double t = std::atan2(std::hypot(double(d[0]), double(d[1])), double(d[2]));
    const double p = std::atan2(double(d[1]), double(d[0]));
    const double a = (t - t0) / st, b = (p - p0) / sp;
    return static_cast<float>(std::exp(-0.5 * (a * a + b * b)) / (2 * kPi * st * sp * std::sin(t0)));
  }
};

PdfEvaluator evaluatorOf(const Lobe& lobe) {
  return [lobe](const std::vector<FloatDirection>& dirs) {
    std::vector<float> v;
    for (const FloatDirection& d : dirs) v.push_back(lobe(d));
    return v;
  };
}

// Two bins split at phi = p0 + 2 sp: the lobe's mass on each side is known.
std::vector<SphereRect> twoBins(const Lobe& l) {
  return {{l.t0 - 0.2, l.t0 + 0.2, l.p0 - 0.5, l.p0 + 2 * l.sp}, {l.t0 - 0.2, l.t0 + 0.2, l.p0 + 2 * l.sp, l.p0 + 0.5}};
}

BinOfDirection binsSplitAt(double phi) {
  return [phi](const FloatDirection& d) { return std::atan2(double(d[1]), double(d[0])) < phi ? 0 : 1; };
}

}  // namespace

TEST(BrdfPdfIntegral, ResolvesALobeMuchNarrowerThanItsBin) {
  const Lobe lobe{1.0, 0.3, 1e-2, 5e-3};  // 1/40 of the bin's width and 1/100 of its length
  PdfIntegralOptions o;
  o.cellTolerance = 1e-7;
  const PdfIntegral r = integratePdf(twoBins(lobe), evaluatorOf(lobe), binsSplitAt(lobe.p0 + 2 * lobe.sp), {}, o);
  const double right = 0.5 * std::erfc(2.0 / std::sqrt(2.0));  // mass beyond 2 sigma in phi
  EXPECT_NEAR(r.total, 1.0, 2e-3);
  EXPECT_NEAR(r.perBin[1], right, 2e-3);
  EXPECT_NEAR(r.perBin[0], 1 - right, 2e-3);
  EXPECT_EQ(r.unresolvedCells, 0);
  EXPECT_LT(r.points, std::size_t(400000)) << "refined where the pdf is flat";
  // Without refinement (one round) the same grid misses most of the lobe: the test needs it.
  o.maxRounds = 1;
  const PdfIntegral coarse = integratePdf(twoBins(lobe), evaluatorOf(lobe), binsSplitAt(lobe.p0 + 2 * lobe.sp), {}, o);
  EXPECT_GT(std::abs(coarse.total - 1.0), 0.05);
}

TEST(BrdfPdfIntegral, APilotSampleFindsALobeBetweenTheQuadraturePoints) {
  // A lobe 1e-6 rad wide in phi at the edge of a 1-rad bin: no midpoint of the
  // first grid comes within 1e4 of its widths, so the tolerance alone accepts 0.
  const Lobe lobe{1.2, -0.4999, 1e-4, 1e-6};
  const std::vector<SphereRect> bin = {{1.1, 1.3, -0.5, 0.5}};
  const BinOfDirection one = [](const FloatDirection&) { return 0; };
  PdfIntegralOptions o;
  o.cellTolerance = 1e-7;
  const PdfIntegral blind = integratePdf(bin, evaluatorOf(lobe), one, {}, o);
  EXPECT_LT(blind.total, 1e-3);
  // Pilot samples as the sampler would draw them: spread over the lobe (a 25 x 25
  // grid over 3 widths each way here), none of them used by the chi-square itself.
  std::vector<PilotPoint> pilots;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j) {
      const double t = lobe.t0 + 0.25 * i * lobe.st, p = lobe.p0 + 0.25 * j * lobe.sp;
      pilots.push_back({t, p, 0, lobe(directionOf(t, p))});
    }
  const PdfIntegral found = integratePdf(bin, evaluatorOf(lobe), one, pilots, o);
  // Cells split around the pilots while the lobe's other slices, between them,
  // can still be accepted empty: about half of the mass is found here (0.49
  // measured), which is what --check's pilot-built bins then bound.
  EXPECT_GT(found.total, 0.4) << found.points << " points, " << found.rounds << " rounds";
  EXPECT_LE(found.total, 1.0 + 1e-3);
}

TEST(BrdfPdfIntegral, UnitFloatDirectionsAreCloserToUnitLength) {
  double plain = 0, chosen = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = 0.0015 * i + 0.01, p = 0.0061 * i - 3;
    const double x = std::sin(t) * std::cos(p), y = std::sin(t) * std::sin(p), z = std::cos(t);
    const double fx = float(x), fy = float(y), fz = float(z);
    plain += std::abs(fx * fx + fy * fy + fz * fz - 1);
    const FloatDirection d = unitFloatDirection(x, y, z);
    chosen += std::abs(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2] - 1);
    EXPECT_LE(std::abs(double(d[0]) - x), 2.5e-7);  // within a step of each component
  }
  EXPECT_LT(chosen, 0.5 * plain);
}
