#pragma once
// The largest alias in a run of alias cells, the one number that says whether
// a table read from a file may be used (every alias must name a cell of it).
// Loading runs it over every block right after that block's checksum, so it
// must cost next to nothing beside the hash (bench/envcdf_checksum.sh).
#include <cstddef>
#include <cstdint>

namespace ibl {

// cells: count cells of 16 bytes, the alias the first u32 of each, at any alignment; 0 when count is 0.
std::uint32_t largestAlias(const char* cells, std::size_t count);

}  // namespace ibl
