#include "envmap/env_distribution_report.hpp"

#include <cstdio>
#include <sstream>

#include "core/json.hpp"
#include "envmap/env_distribution_file.hpp"

namespace ibl {

namespace {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string envInfoText(const EnvDistributionInfo& info, const std::string& file, std::uint64_t fileBytes) {
  std::ostringstream o;
  o << "file:              " << file << " (" << fileBytes << " bytes)\n"
    << "format version:    " << kEnvCdfVersion << "\n"
    << "source:            " << info.source << "\n"
    << "source hash:       " << hex64(info.sourceHash) << " (FNV-1a 64 over 32-bit words, per face row)\n"
    << "face size:         " << info.faceSize << " (" << 6ull * info.faceSize * info.faceSize << " texels)\n"
    << "source channels:   " << info.channels << "\n"
    << "weighting:         " << weightingName(info.weighting) << "\n"
    << "mis compensation:  " << (info.misCompensated ? "yes (mean subtracted; for mis only)" : "no") << "\n"
    << "compensation mean: " << num(info.compensationMean) << "\n"
    << "total power:       " << num(info.totalPower) << "\n"
    << "sampled power:     " << num(info.sampledPower) << "\n"
    << "sampling:          "
    << (info.uniformFallback() ? "uniform sphere (no power), pdf 1/(4 pi)" : "alias table, uniform in face plane")
    << "\n"
    << "build options:     " << info.buildOptions << "\n";
  return o.str();
}

std::string envInfoJson(const EnvDistributionInfo& info, const std::string& file, std::uint64_t fileBytes) {
  std::ostringstream o;
  o << "{\n"
    << "  \"file\": " << jsonString(file) << ",\n"
    << "  \"fileBytes\": " << fileBytes << ",\n"
    << "  \"formatVersion\": " << kEnvCdfVersion << ",\n"
    << "  \"source\": " << jsonString(info.source) << ",\n"
    << "  \"sourceHash\": \"" << hex64(info.sourceHash) << "\",\n"
    << "  \"faceSize\": " << info.faceSize << ",\n"
    << "  \"texels\": " << 6ull * info.faceSize * info.faceSize << ",\n"
    << "  \"channels\": " << info.channels << ",\n"
    << "  \"weighting\": \"" << weightingName(info.weighting) << "\",\n"
    << "  \"misCompensation\": " << (info.misCompensated ? "true" : "false") << ",\n"
    << "  \"compensationMean\": " << num(info.compensationMean) << ",\n"
    << "  \"totalPower\": " << num(info.totalPower) << ",\n"
    << "  \"sampledPower\": " << num(info.sampledPower) << ",\n"
    << "  \"uniformFallback\": " << (info.uniformFallback() ? "true" : "false") << ",\n"
    << "  \"buildOptions\": " << jsonString(info.buildOptions) << "\n"
    << "}\n";
  return o.str();
}

}  // namespace ibl
