#include "brdf/check_report.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

#include "brdf/check_parameters.hpp"

namespace ibl::brdf {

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
    std::string failures, worstAngle;
    bool warn = false;
    for (const CaseResult& c : report.cases) {
      if (c.set != set) continue;
      bad += c.badValues;
      if (c.pValue < minP) minP = c.pValue;
      maxInt = std::max(maxInt, c.pdfIntegral), diff = std::max(diff, c.mismatchShare);
      albedo = std::max(albedo, c.albedo), recip = std::max(recip, c.reciprocity);
      warn = warn || c.warnAlbedo || c.warnReciprocity;
      const std::string at = "@" + formatParameter(c.viewAngle);
      if (c.failValues) failures += " values" + at;
      if (c.failChiSquare) failures += " chi2" + at;
      if (c.failIntegral) failures += " integral" + at;
      if (c.failMismatch) failures += " pdf" + at;
    }
    out << std::left << std::setw(28) << set.substr(0, 27) << std::right << std::setw(7) << bad << std::setw(11)
        << std::setprecision(3) << minP << std::setw(10) << std::setprecision(4) << maxInt << std::setw(11)
        << std::setprecision(3) << diff << std::setw(9) << std::setprecision(4) << albedo << std::setw(10)
        << std::setprecision(3) << recip << "  "
        << (failures.empty() ? (warn ? "pass (warning)" : "pass") : "FAIL:" + failures) << "\n";
  }
  out << (report.passed() ? "PASS" : "FAIL") << " (" << report.cases.size() << " cases, " << report.warnings()
      << " with warnings)\n";
}

std::string checkJson(const CheckReport& report) {
  std::ostringstream s;
  s << std::setprecision(9);
  s << "{\"passed\": " << (report.passed() ? "true" : "false") << ", \"p_threshold\": " << report.pThreshold
    << ", \"cases\": [";
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    const CaseResult& c = report.cases[i];
    s << (i ? ", " : "") << "{\"set\": \"" << c.set << "\", \"view_angle\": " << c.viewAngle
      << ", \"bad_values\": " << c.badValues << ", \"chi_square\": " << c.chiSquare << ", \"dof\": " << c.dof
      << ", \"p_value\": " << c.pValue << ", \"pdf_integral\": " << c.pdfIntegral
      << ", \"pdf_mismatch_share\": " << c.mismatchShare << ", \"pdf_max_mismatch\": " << c.maxMismatch
      << ", \"albedo\": " << c.albedo << ", \"reciprocity\": " << c.reciprocity
      << ", \"chi_square_retried\": " << (c.retried ? "true" : "false")
      << ", \"failed\": " << (c.failed() ? "true" : "false")
      << ", \"warnings\": " << ((c.warnAlbedo || c.warnReciprocity) ? "true" : "false") << "}";
  }
  s << "]}";
  return s.str();
}

}  // namespace ibl::brdf
