// --check catches errors of 1% and NaNs wherever it looks: crafted wrong .brdf
// files that the check before the value scan, the corners, the mass test and the
// tight integral passed (each noted below), and anisotropic sets seen at several
// azimuths.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "brdf/check.hpp"
#include "brdf/compiled_brdf.hpp"
#include "core/data_paths.hpp"
#include "gl_test_context.hpp"

using namespace ibl;
using namespace ibl::brdf;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

CheckReport check(const std::string& name, const std::string& text, const CheckOptions& o) {
  const fs::path p = fs::temp_directory_path() / ("brdf_cover_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  const CheckReport r = runCheck(compileBrdfFile(p.string(), {}), o);
  fs::remove(p);
  return r;
}

long scanBad(const CheckReport& r) {
  long bad = 0;
  for (const ScanResult& s : r.scans) bad += s.bad();
  return bad;
}

bool anyCase(const CheckReport& r, bool CaseResult::*flag) {
  for (const CaseResult& c : r.cases)
    if (c.*flag) return true;
  return false;
}

const std::string kLambertBrdf = "    return scale * albedo / PI;";
const std::string kGgxPdf = "    return ggxD(h) / ((1.0 + ggxLambda(v)) * 4.0 * v.z);";

}  // namespace

// GGX at alpha 1: half the samples reflect under the horizon (pdf 0), so a pdf
// 1.5% low moves only 0.7% of the samples' worth of mass into the "no sample"
// cell, which the chi-square's 400 degrees of freedom dilute: before, the check
// passed this at 0, 30 and 60 degrees. The mass test compares the share of
// samples returned with the pdf's integral directly.
TEST(BrdfCheckCoverage, APdfOnePointFivePercentLowFails) {
  test::glContext();
  std::string ggx = readFile(dataPath("brdfs/ggx.brdf"));
  ggx = replaced(ggx, "float alpha 0.0001 1 0.3", "float alpha 1 1 1");
  ggx = replaced(ggx, "float anisotropy 0 0.9 0", "float anisotropy 0 0 0");
  ggx = replaced(ggx, "float f0 0 1 0.04", "float f0 0.04 0.04 0.04");
  CheckOptions o;
  o.viewAngles = {0.0, 30.0, 60.0};
  const CheckReport right = check("ggx_a1.brdf", ggx, o);
  EXPECT_TRUE(right.passed());
  const CheckReport low = check("ggx_low.brdf", replaced(ggx, kGgxPdf, "    return 0.985 * " + kGgxPdf.substr(11)), o);
  EXPECT_FALSE(low.passed());
  for (const CaseResult& c : low.cases) {
    EXPECT_TRUE(c.failMass) << c.viewAngle << " p " << c.massP << " " << c.sampledShare << " " << c.expectedShare;
    EXPECT_FALSE(c.failMismatch);  // the sampler's pdf is pdfBRDF: consistent, and wrong
  }
}

// A pdf 0.8% high integrates to 1.008: before, the integral could exceed 1 by 1e-2.
TEST(BrdfCheckCoverage, APdfUnderOnePercentHighFailsTheIntegral) {
  test::glContext();
  std::string lambert = readFile(dataPath("brdfs/lambert.brdf"));
  lambert = replaced(lambert, "pdf = z / PI;", "pdf = 1.008 * z / PI;");
  lambert = replaced(lambert, "return max(dot(L, N), 0.0) / PI;", "return 1.008 * max(dot(L, N), 0.0) / PI;");
  CheckOptions o;
  o.viewAngles = {0.0, 60.0};
  const CheckReport r = check("lambert_high.brdf", lambert, o);
  ASSERT_FALSE(r.cases.empty());
  for (const CaseResult& c : r.cases) {
    EXPECT_TRUE(c.failIntegral) << c.pdfIntegral << " tolerance " << c.integralTolerance;
    EXPECT_LE(c.integralTolerance, 2e-3);
  }
}

// Lambert with a NaN where the view meets `viewCondition` (GLSL on phiV and tV,
// the view's azimuth and angle from N in degrees) and the light is between 63
// and 72.5 degrees from N, so that f(V, L), the reciprocity probe, never meets
// it at the check's view angles. Checked at views 0 and 60; the scan's first
// bad view is returned with the report.
static CheckReport lambertWithNanWhere(const std::string& name, const std::string& viewCondition) {
  const std::string lambert = readFile(dataPath("brdfs/lambert.brdf"));
  const std::string nan =
      "    float phiV = degrees(atan(dot(V, Y), dot(V, X)));\n"
      "    float tV = degrees(acos(clamp(dot(V, N), -1.0, 1.0)));\n"
      "    if (dot(L, N) > 0.3 && dot(L, N) < 0.45 && " +
      viewCondition + ") return vec3(sqrt(-1.0 - L.z));\n" + kLambertBrdf;
  CheckOptions o;
  o.viewAngles = {0.0, 60.0};
  const CheckReport r = check(name, replaced(lambert, kLambertBrdf, nan), o);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(anyCase(r, &CaseResult::failValues));  // the full cases do not see it
  EXPECT_FALSE(r.scans.empty());
  return r;
}

// NaN only for views at 60 degrees of azimuth (within 1.5): the full cases look
// at azimuth 0.5 rad (28.6 degrees), and the check before passed it at all five
// view angles; the scan's views cover every azimuth.
TEST(BrdfCheckCoverage, ANanOnlyAtSixtyDegreesOfViewAzimuthFails) {
  test::glContext();
  const CheckReport r = lambertWithNanWhere("lambert_nan_phi.brdf", "abs(phiV - 60.0) < 1.5");
  ASSERT_FALSE(r.scans.empty());
  EXPECT_GT(r.scans[0].badF, 0);
  EXPECT_NEAR(r.scans[0].firstBadPhi, 60.0, 3.0);
}

// NaN only for views between 60.2 and 60.8 degrees from N: the check before
// passed it at all five view angles (60 exactly is outside); the scan's 256
// strata over [0, 89.9] are 0.35 degrees wide.
TEST(BrdfCheckCoverage, ANanOnlyNearSixtyDegreesFromTheNormalFails) {
  test::glContext();
  const CheckReport r = lambertWithNanWhere("lambert_nan_theta.brdf", "tV > 60.2 && tV < 60.8");
  ASSERT_FALSE(r.scans.empty());
  EXPECT_GT(r.scans[0].badF, 0);
  EXPECT_NEAR(r.scans[0].firstBadTheta, 60.5, 1.0);
}

// NaN only where alpha is at its minimum and anisotropy at its maximum: one
// parameter at a time never tried it; the corners do.
TEST(BrdfCheckCoverage, ANanOnlyAtACornerOfTwoParametersFails) {
  test::glContext();
  std::string ggx = readFile(dataPath("brdfs/ggx.brdf"));
  ggx = replaced(ggx, "float f0 0 1 0.04", "float f0 0.04 0.04 0.04");
  ggx =
      replaced(ggx, "    if (l.z <= 0.0 || v.z <= 0.0) return vec3(0.0);\n    vec3 h = normalize(l + v);\n    float F",
               "    if (l.z <= 0.0 || v.z <= 0.0) return vec3(0.0);\n"
               "    if (alpha < 0.0002 && anisotropy > 0.89) return vec3(sqrt(-1.0 - l.z * l.z));\n"
               "    vec3 h = normalize(l + v);\n    float F");
  CheckOptions o;
  o.viewAngles = {30.0};
  const CheckReport r = check("ggx_corner_nan.brdf", ggx, o);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(anyCase(r, &CaseResult::failValues));  // no end set has both
  std::set<std::string> bad;
  for (const ScanResult& s : r.scans)
    if (s.bad() > 0) bad.insert(s.set);
  EXPECT_EQ(bad, (std::set<std::string>{"corner alpha=0.0001 anisotropy=0.9"}));
  EXPECT_GT(scanBad(r), 1000);  // every view of that corner
}

// The scan finds which sets are anisotropic; those get three azimuths per view
// angle above 0, the isotropic ones one.
TEST(BrdfCheckCoverage, AnisotropicSetsAreCheckedAtSeveralAzimuths) {
  test::glContext();
  std::string ggx = readFile(dataPath("brdfs/ggx.brdf"));
  ggx = replaced(ggx, "float alpha 0.0001 1 0.3", "float alpha 0.3 0.3 0.3");
  ggx = replaced(ggx, "float anisotropy 0 0.9 0", "float anisotropy 0 0.9 0");
  ggx = replaced(ggx, "float f0 0 1 0.04", "float f0 0.04 0.04 0.04");
  CheckOptions o;
  o.viewAngles = {0.0, 60.0};
  const CheckReport r = check("ggx_aniso.brdf", ggx, o);
  EXPECT_TRUE(r.passed());
  std::map<std::string, std::set<double>> phis;
  for (const CaseResult& c : r.cases)
    if (c.viewAngle == 60.0) phis[c.set].insert(c.viewPhi);
  EXPECT_EQ(phis["defaults"].size(), 1u);        // anisotropy 0
  EXPECT_EQ(phis["anisotropy=0.9"].size(), 3u);  // alpha_x / alpha_y = 2.9
  ASSERT_GE(r.scans.size(), 2u);
  EXPECT_FALSE(r.scans[0].anisotropic) << r.scans[0].anisotropicShare;  // the defaults
  EXPECT_TRUE(r.scans[1].anisotropic) << r.scans[1].anisotropicShare;   // anisotropy=0.9
}
