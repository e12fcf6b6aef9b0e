// The MERL .binary reader. A real file is 35 MB, too big to mutate usefully, so
// the first input byte picks the mode: odd, the rest of the input is the file as
// it is (header and size checks); even, the next 12 bytes are the header and the
// rest is tiled over a table of the right size (the value checks: NaN, Inf,
// negative entries). An accepted table holds finite, non-negative values.
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "measured/merl_table.hpp"

namespace {

void fuzzMerl(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const char* rest = reinterpret_cast<const char*>(data + 1);
  const std::size_t n = size - 1;
  std::string file;
  if (data[0] & 1) {
    file.assign(rest, n);
  } else {
    if (n < 12) return;
    file.assign(rest, 12);
    file.resize(ibl::measured::kMerlFileBytes);
    for (std::size_t k = 12; k < file.size(); ++k) file[k] = n > 12 ? rest[12 + (k - 12) % (n - 12)] : '\0';
  }
  try {
    const ibl::measured::MerlTable table = ibl::measured::parseMerlBytes("fuzz.binary", file);
    FUZZ_CHECK(table.rgb.size() == ibl::measured::kMerlCells * 3);
    for (float v : table.rgb) FUZZ_CHECK(std::isfinite(v) && v >= 0.0f);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("merl", fuzzMerl)
