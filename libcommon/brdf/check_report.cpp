#include "brdf/check_report.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

#include "brdf/check_parameters.hpp"

namespace ibl::brdf {

namespace {

constexpr double kDefaultPhi = 0.5;  // CheckOptions::viewPhi: not named in the table

// "@60", or "@60/1.55" at another azimuth (radians).
std::string where(const CaseResult& c) {
  std::string at = "@" + formatParameter(c.viewAngle);
  if (c.viewPhi != kDefaultPhi) at += "/" + formatParameter(c.viewPhi);
  return at;
}

// The value scan: one summary line, then a line per set with bad values.
void printScans(std::ostream& out, const CheckReport& report) {
  long pixels = 0, anisotropic = 0;
  for (const ScanResult& s : report.scans) pixels += s.pixels, anisotropic += s.anisotropic;
  out << "value scan: " << report.scans.size() << " parameter sets x "
      << (report.scans.empty() ? 0 : report.scans[0].pixels) << " views, " << anisotropic << " anisotropic\n";
  for (const ScanResult& s : report.scans) {
    if (s.bad() == 0) continue;
    out << "  FAIL " << s.set << ": NaN, Inf or negative in " << s.bad() << " of " << s.pixels << " views (f " << s.badF
        << ", pdfBRDF " << s.badPdf << ", sampler " << s.badSample << ", at the sampled L " << s.badAtSample
        << "), first near view " << std::setprecision(4) << s.firstBadTheta << " deg from N, phi " << s.firstBadPhi
        << " deg\n";
  }
}

// For each case that failed the chi-square: the bin adding most to it.
void printWorstBins(std::ostream& out, const CheckReport& report) {
  for (const CaseResult& c : report.cases) {
    if (!c.failChiSquare || c.worstBin.bin < 0) continue;
    const BinMismatch& w = c.worstBin;
    out << std::setprecision(6) << "  chi2 " << c.set << where(c) << ": worst bin ";
    if (w.noSample)
      out << "\"no sample\"";
    else
      out << "theta [" << std::setprecision(6) << w.rect.theta0 << ", " << w.rect.theta1 << "] phi [" << w.rect.phi0
          << ", " << w.rect.phi1 << "]";
    out << " observed " << w.observed << " expected " << w.expected << " +- " << w.uncertainty << "\n";
  }
}

}  // namespace

void printCheckTable(std::ostream& out, const CheckReport& report) {
  out << report.brdf << ": --check, chi-square p threshold " << std::setprecision(3) << report.pThreshold << "\n";
  out << std::left << std::setw(28) << "parameter set" << std::right << std::setw(7) << "bad" << std::setw(11)
      << "min p" << std::setw(10) << "max int" << std::setw(11) << "pdf diff" << std::setw(9) << "albedo"
      << std::setw(10) << "recip"
      << "  verdict\n";
  std::vector<std::string> order;
  for (const CaseResult& c : report.cases)
    if (std::find(order.begin(), order.end(), c.set) == order.end()) order.push_back(c.set);
  for (const std::string& set : order) {
    long bad = 0;
    double minP = 1, maxInt = 0, diff = 0, albedo = 0, recip = 0;
    std::string failures;
    bool warn = false;
    for (const CaseResult& c : report.cases) {
      if (c.set != set) continue;
      bad += c.badValues;
      if (c.pValue < minP) minP = c.pValue;
      maxInt = std::max(maxInt, c.pdfIntegral), diff = std::max(diff, c.mismatchShare);
      albedo = std::max(albedo, c.albedo), recip = std::max(recip, c.reciprocity);
      warn = warn || c.warnAlbedo || c.warnReciprocity;
      const std::string at = where(c);
      if (c.failValues) failures += " values" + at;
      if (c.failChiSquare) failures += " chi2" + at;
      if (c.failMass) failures += " mass" + at;
      if (c.failIntegral) failures += " integral" + at;
      if (c.failMismatch) failures += " pdf" + at;
    }
    out << std::left << std::setw(28) << set.substr(0, 27) << std::right << std::setw(7) << bad << std::setw(11)
        << std::setprecision(3) << minP << std::setw(10) << std::setprecision(4) << maxInt << std::setw(11)
        << std::setprecision(3) << diff << std::setw(9) << std::setprecision(4) << albedo << std::setw(10)
        << std::setprecision(3) << recip << "  "
        << (failures.empty() ? (warn ? "pass (warning)" : "pass") : "FAIL:" + failures) << "\n";
  }
  printScans(out, report);
  printWorstBins(out, report);
  out << (report.passed() ? "PASS" : "FAIL") << " (" << report.cases.size() << " cases, " << report.scans.size()
      << " scanned sets, " << report.warnings() << " with warnings)\n";
}

std::string checkJson(const CheckReport& report) {
  std::ostringstream s;
  s << std::setprecision(9);
  s << "{\"passed\": " << (report.passed() ? "true" : "false") << ", \"p_threshold\": " << report.pThreshold
    << ", \"cases\": [";
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    const CaseResult& c = report.cases[i];
    s << (i ? ", " : "") << "{\"set\": \"" << c.set << "\", \"view_angle\": " << c.viewAngle
      << ", \"view_phi\": " << c.viewPhi << ", \"bad_values\": " << c.badValues << ", \"chi_square\": " << c.chiSquare
      << ", \"dof\": " << c.dof << ", \"p_value\": " << c.pValue << ", \"pdf_integral\": " << c.pdfIntegral
      << ", \"integral_tolerance\": " << c.integralTolerance << ", \"quadrature_points\": " << c.quadraturePoints
      << ", \"unresolved_cells\": " << c.unresolvedCells << ", \"sampled_share\": " << c.sampledShare
      << ", \"expected_share\": " << c.expectedShare << ", \"mass_p\": " << c.massP << ", \"worst_bin\": {\"theta\": ["
      << c.worstBin.rect.theta0 << ", " << c.worstBin.rect.theta1 << "], \"phi\": [" << c.worstBin.rect.phi0 << ", "
      << c.worstBin.rect.phi1 << "], \"observed\": " << c.worstBin.observed << ", \"expected\": " << c.worstBin.expected
      << ", \"uncertainty\": " << c.worstBin.uncertainty << "}"
      << ", \"pdf_mismatch_share\": " << c.mismatchShare << ", \"pdf_max_mismatch\": " << c.maxMismatch
      << ", \"albedo\": " << c.albedo << ", \"reciprocity\": " << c.reciprocity
      << ", \"chi_square_retried\": " << (c.retried ? "true" : "false")
      << ", \"failed\": " << (c.failed() ? "true" : "false")
      << ", \"warnings\": " << ((c.warnAlbedo || c.warnReciprocity) ? "true" : "false") << "}";
  }
  s << "], \"scans\": [";
  for (std::size_t i = 0; i < report.scans.size(); ++i) {
    const ScanResult& c = report.scans[i];
    s << (i ? ", " : "") << "{\"set\": \"" << c.set << "\", \"views\": " << c.pixels << ", \"bad_f\": " << c.badF
      << ", \"bad_pdf\": " << c.badPdf << ", \"bad_sample\": " << c.badSample
      << ", \"bad_at_sample\": " << c.badAtSample << ", \"anisotropic\": " << (c.anisotropic ? "true" : "false")
      << ", \"anisotropic_share\": " << c.anisotropicShare << "}";
  }
  s << "]}";
  return s.str();
}

}  // namespace ibl::brdf
