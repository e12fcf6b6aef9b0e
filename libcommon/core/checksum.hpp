#pragma once
// The whole-payload checksum of the cache files (.envcdf, the tabulated
// sampling cache), from Debian's libxxhash: XXH3-64 of the header bytes
// followed by the XXH3-64 digests (u64, little-endian) of the body's 256 KiB
// blocks. The blocks are hashed in parallel on every core, and a reader's own
// check of a block runs right after its hash, while it is still in cache. For a
// 2048-face table that is about 1% of brdf-render's or envcdf sample's load (the
// GL upload), and half as much again as envcdf info's (mapping, one scan) alone
// (bench/envcdf_checksum.sh). It catches a flipped bit anywhere, which the
// source hash (of what the cache was built from) cannot. Not cryptographic.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

namespace ibl {

inline constexpr std::size_t kChecksumBlock = std::size_t(1) << 18;  // 256 KiB: a block stays in L2

// visit(offset, block), when given, is called for every block of body once it is hashed,
// on the thread that hashed it; an exception it throws is rethrown here.
using ChecksumBlockVisitor = std::function<void(std::size_t offset, std::span<const char> block)>;
std::uint64_t payloadChecksum(std::span<const char> head, std::span<const char> body,
                              const ChecksumBlockVisitor& visit = {});

}  // namespace ibl
