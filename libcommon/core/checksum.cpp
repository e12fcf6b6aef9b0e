#include "core/checksum.hpp"

#include <xxhash.h>
#if defined(__x86_64__)
#include <xxh_x86dispatch.h>  // Debian's libxxhash picks AVX2/AVX-512 at run time here
#define BRDFIBL_XXH3 XXH3_64bits_dispatch
#else
#define BRDFIBL_XXH3 XXH3_64bits
#endif

#include <bit>
#include <vector>

#include "core/parallel.hpp"

namespace ibl {

static_assert(std::endian::native == std::endian::little, "block digests are stored little-endian");

std::uint64_t payloadChecksum(std::span<const char> head, std::span<const char> body,
                              const ChecksumBlockVisitor& visit) {
  const std::size_t blocks = (body.size() + kChecksumBlock - 1) / kChecksumBlock;
  std::vector<std::uint64_t> digests(blocks);
  // Small bodies on this thread: starting threads would cost more than hashing.
  parallelFor(blocks, blocks > 8 ? 0 : 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const std::span<const char> block =
          body.subspan(b * kChecksumBlock, std::min(kChecksumBlock, body.size() - b * kChecksumBlock));
      digests[b] = BRDFIBL_XXH3(block.data(), block.size());
      if (visit) visit(b * kChecksumBlock, block);
    }
  });
  XXH3_state_t* state = XXH3_createState();
  XXH3_64bits_reset(state);
  XXH3_64bits_update(state, head.data(), head.size());
  XXH3_64bits_update(state, digests.data(), digests.size() * sizeof(std::uint64_t));
  const std::uint64_t h = XXH3_64bits_digest(state);
  XXH3_freeState(state);
  return h;
}

}  // namespace ibl
