// The compiled .brdfc reader. Each input is read twice: as it is, and with its
// header and checksum repaired around bytes 20 to size - 8 as the payload, so mutations
// reach the payload parser instead of stopping at the checksum. A payload that
// parses must write back to the very same bytes.
#include <cstring>

#include "brdf/brdfc_format.hpp"
#include "core/error.hpp"
#include "fuzz_target.hpp"

namespace {

void readBack(const std::string& bytes) {
  try {
    const ibl::brdf::CompiledBrdf brdf = ibl::brdf::parseBrdfc(bytes, "fuzz.brdfc");
    FUZZ_CHECK(ibl::brdf::brdfcBytes(brdf) == bytes);
    ibl::brdf::rebuildCommand("fuzz.brdfc", brdf);
  } catch (const ibl::ToolError&) {
  }
}

void fuzzBrdfc(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  readBack(bytes);
  const std::string body = size >= 28 ? bytes.substr(20, size - 28) : bytes.substr(std::min<std::size_t>(size, 20));
  std::string repaired(ibl::brdf::kBrdfcMagic, sizeof ibl::brdf::kBrdfcMagic);
  const std::uint32_t version = ibl::brdf::kBrdfcVersion;
  const std::uint64_t bodySize = body.size(), sum = ibl::brdf::hashBytes(body);
  repaired.append(reinterpret_cast<const char*>(&version), sizeof version);
  repaired.append(reinterpret_cast<const char*>(&bodySize), sizeof bodySize);
  repaired += body;
  repaired.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  if (repaired != bytes) readBack(repaired);
}

}  // namespace

BRDFIBL_FUZZ_TARGET("brdfc", fuzzBrdfc)
