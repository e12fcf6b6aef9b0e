#include "brdf/param_table.hpp"

#include <iomanip>
#include <sstream>

#include "core/json.hpp"

namespace ibl::brdf {

namespace {
std::string values(const Parameter& p, const std::array<float, 3>& v) {
  std::ostringstream s;
  s << std::setprecision(6) << v[0];
  if (p.type == ParamType::Color) s << "," << v[1] << "," << v[2];
  return s.str();
}
}  // namespace

std::string parametersTable(const std::vector<Parameter>& parameters) {
  std::ostringstream s;
  s << std::left << std::setw(20) << "name" << std::setw(7) << "type" << std::setw(14) << "min" << std::setw(14)
    << "max" << std::setw(24) << "default"
    << "value\n";
  for (const Parameter& p : parameters) {
    const bool ranged = p.type == ParamType::Float;
    std::ostringstream lo, hi;
    lo << std::setprecision(9) << p.min;
    hi << std::setprecision(9) << p.max;
    s << std::left << std::setw(20) << p.name << std::setw(7) << typeName(p.type) << std::setw(14)
      << (ranged ? lo.str() : "-") << std::setw(14) << (ranged ? hi.str() : "-") << std::setw(24)
      << values(p, p.defaults) << values(p, p.value) << "\n";
  }
  return s.str();
}

std::string parametersJson(const std::vector<Parameter>& parameters) {
  std::ostringstream s;
  s << std::setprecision(9) << "[";
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const Parameter& p = parameters[i];
    const int n = p.type == ParamType::Color ? 3 : 1;
    s << (i ? ", " : "") << "{\"name\": " << jsonString(p.name) << ", \"type\": \"" << typeName(p.type)
      << "\", \"line\": " << p.line;
    if (p.type == ParamType::Float) s << ", \"min\": " << p.min << ", \"max\": " << p.max;
    for (const auto& [key, v] : {std::pair{"default", p.defaults}, std::pair{"value", p.value}}) {
      s << ", \"" << key << "\": ";
      if (n == 3)
        s << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
      else if (p.type == ParamType::Bool)
        s << (v[0] != 0 ? "true" : "false");
      else
        s << v[0];
    }
    s << "}";
  }
  s << "]";
  return s.str();
}

std::string summaryJson(const CompiledBrdf& brdf, const std::string& checkJson) {
  std::ostringstream s;
  const Provided& p = brdf.provided;
  s << "{\"brdf\": " << jsonString(brdf.displayName) << ", \"parameters\": " << parametersJson(brdf.parameters)
    << ", \"provides\": {\"BRDF\": " << p.brdfLine << ", \"sampleBRDF\": " << p.sampleLine
    << ", \"pdfBRDF\": " << p.pdfLine << ", \"PI\": " << p.piLine << "}"
    << ", \"default_sampling\": " << (p.hasSampler() ? "false" : "true") << ", \"modes\": [";
  for (std::size_t i = 0; i < brdf.modes.size(); ++i) s << (i ? ", " : "") << jsonString(brdf.modes[i]);
  s << "]";
  if (!checkJson.empty()) s << ", \"check\": " << checkJson;
  s << "}";
  return s.str();
}

std::vector<std::string> compileAllModes(const CompiledBrdf& brdf) {
  buildProgram(brdf.displayName, brdf.library, "brdf/compile_probe.frag");
  std::vector<std::string> modes;
  for (const std::string& file : renderModeFiles()) {
    const std::string mode = file.substr(7, file.size() - 12);  // render/<mode>.frag
    if (!modeRefusal(mode, brdf.provided, brdf.displayName).empty()) continue;
    buildProgram(brdf.displayName, brdf.library, file);
    modes.push_back(file);
  }
  return modes;
}

}  // namespace ibl::brdf
