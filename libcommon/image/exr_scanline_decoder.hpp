#pragma once
// A faster decoder for the EXR files this project reads most: one part of scan
// lines, no, RLE, ZIPS or ZIP compression, half or float channels at full
// resolution. It decodes from the whole file in memory, each chunk in one pass
// (inflate with libdeflate or un-RLE, OpenEXR's predictor and byte reordering,
// then half/float straight into the interleaved float image), chunks spread over
// threads. OpenEXR 3.1's reader inflates with zlib, copies through its frame
// buffer and keeps one line buffer per task; this took half the time of reading
// a 2k x 1k zip map (docs/conventions.md, "Reading EXR").
//
// It decodes a chunk only when it is exactly what OpenEXR would decode without a
// question: its y and size as the layout says, data that decompresses to exactly
// the chunk's bytes. Anything else, another layout or compression, and every
// irregular chunk, is declined, and the caller reads the file with Imf::InputFile,
// which decodes it or refuses it in its own words. Where it decodes, the pixels
// are OpenEXR's, bit for bit (half to float through Imath's own conversion).
#include <cstdint>
#include <span>

#include <OpenEXR/ImfHeader.h>

#include "image/image.hpp"

namespace ibl {

// Whether the header is a layout decodeExrScanlines handles (the chunks are checked as they are decoded).
bool exrScanlinesDecodable(const Imf::Header& header, int fileVersion);

// Fills image (width x height x channels of the data window, channel k of the
// image being the file channel named image.channelNames[k]) from `file`, whose
// chunk offset table starts at tableOffset. False, with the pixels unspecified,
// when it declines (see above). threads <= 0: every core.
bool decodeExrScanlines(std::span<const char> file, const Imf::Header& header, std::uint64_t tableOffset, Image& image,
                        int threads);

}  // namespace ibl
