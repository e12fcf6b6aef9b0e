// The .envcdf reader, then what `envcdf info` and `envcdf pdf-image` do with a
// distribution that passed it: every table the reader accepts must be safe to use.
#include <cmath>

#include "core/error.hpp"
#include "envmap/alias_table.hpp"
#include "envmap/env_distribution_file.hpp"
#include "envmap/env_distribution_report.hpp"
#include "envmap/env_pdf_image.hpp"
#include "fuzz_target.hpp"

namespace {

void fuzzEnvCdf(const std::uint8_t* data, std::size_t size) {
  const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
  try {
    const ibl::EnvDistribution dist = ibl::parseEnvDistribution(bytes, "fuzz.envcdf");
    FUZZ_CHECK(dist.table.size() == dist.info.cellCount());
    ibl::envInfoText(dist.info, "fuzz.envcdf", size);
    ibl::envInfoJson(dist.info, "fuzz.envcdf", size);
    ibl::rebuildCommand(dist.info, "fuzz.envcdf");
    for (const std::string mode : {"env-is", "mis"}) {
      try {
        ibl::checkDistributionForMode(dist.info, "fuzz.envcdf", mode);
      } catch (const ibl::ToolError&) {
      }
    }
    if (!dist.table.empty()) {
      const std::vector<double> p = ibl::aliasProbabilities(dist.table);
      double sum = 0;
      for (double v : p) sum += v;
      FUZZ_CHECK(std::abs(sum - 1) < 1e-9);  // whatever the thresholds, an alias table's cells share one unit
      const auto n = static_cast<std::uint32_t>(dist.table.size());
      for (std::uint32_t hi : {0u, 0x80000000u, 0xffffffffu}) {
        const std::uint32_t cell = ibl::aliasSelect(dist.table, ibl::aliasIndex(hi, hi, n), hi, ~hi);
        FUZZ_CHECK(cell < n);
      }
    }
    ibl::envPdfLatlong(dist, 8, 1);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("envcdf", fuzzEnvCdf)
