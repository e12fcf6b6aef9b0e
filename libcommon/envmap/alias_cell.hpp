#pragma once
// One cell of the environment's alias table: 16 bytes, one RGBA32UI texel in
// the shader's table (see alias_table.hpp for what the fields mean).
#include <cstdint>

namespace ibl {

struct AliasCell {
  std::uint32_t alias = 0;
  std::uint32_t thresholdHi = 0;  // T = thresholdHi * 2^32 + thresholdLo: keep the cell when r64 < T
  std::uint32_t thresholdLo = 0;
  float probability = 0;  // what the table gives this cell (enumerated), for pdfs
};

}  // namespace ibl
