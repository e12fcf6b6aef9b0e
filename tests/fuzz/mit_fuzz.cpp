// The MIT CSAIL anisotropic .dat reader (measured/mit_table). The header gives
// the bin counts, so a small table (a few bins per axis, a few hundred bytes)
// goes through the header, size and value checks at full speed; the dataset's
// own 45 x 45 x 180 x 90 size is one header away. An accepted table holds
// finite, non-negative values, counts its missing entries within the table, and
// writes back (mitBytes) to bytes the reader takes to the same table.
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fuzz_target.hpp"
#include "measured/mit_table.hpp"

namespace {

void fuzzMit(const std::uint8_t* data, std::size_t size) {
  const std::string_view file(reinterpret_cast<const char*>(data), size);
  try {
    const ibl::measured::MitTable table = ibl::measured::parseMitBytes("fuzz.dat", file);
    const std::size_t cells = table.dims.cells();
    FUZZ_CHECK(table.rgb.size() == cells * 3);
    FUZZ_CHECK(table.missing <= cells * 3);
    FUZZ_CHECK(size == ibl::measured::kMitHeaderBytes + cells * 12);
    for (float v : table.rgb) FUZZ_CHECK(std::isfinite(v) && v >= 0.0f);
    const ibl::measured::MitTable again =
        ibl::measured::parseMitBytes("again.dat", ibl::measured::mitBytes(table.dims, table.rgb));
    FUZZ_CHECK(again.rgb == table.rgb && again.missing == 0);
  } catch (const ibl::ToolError&) {
  }
}

}  // namespace

BRDFIBL_FUZZ_TARGET("mit", fuzzMit)
