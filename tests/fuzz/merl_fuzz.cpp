// The MERL .binary reader. A real file is 35 MB, too big to mutate usefully, so
// the first input byte picks the mode, and the rest of the input is the file:
// odd, parsed as the real 90 x 90 x 180 table (header and size checks: any input
// short of 35 MB stops there); even, parsed by the same reader for a 2 x 3 x 4
// table (MerlShape, the reader's test seam), so a 588-byte input goes through the
// header, size and value checks (NaN, Inf, negative entries) at thousands of
// executions a second. An accepted table holds finite, non-negative values.
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "measured/merl_table.hpp"

namespace {

constexpr ibl::measured::MerlShape kSmallShape{2, 3, 4};

void fuzzMerl(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string_view file(reinterpret_cast<const char*>(data + 1), size - 1);
  const ibl::measured::MerlShape shape = data[0] & 1 ? ibl::measured::MerlShape{} : kSmallShape;
  try {
    const ibl::measured::MerlTable table = ibl::measured::parseMerlBytes("fuzz.binary", file, shape);
    FUZZ_CHECK(table.rgb.size() == shape.cells() * 3);
    FUZZ_CHECK(table.missing <= shape.cells() * 3);
    for (float v : table.rgb) FUZZ_CHECK(std::isfinite(v) && v >= 0.0f);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("merl", fuzzMerl)
