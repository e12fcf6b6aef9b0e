#pragma once
// A walk over an EXR file's header attributes before OpenEXR parses them:
// OpenEXR 3.1 sizes an attribute's buffer from the size the header claims
// (a string attribute claiming 2 GB in a 100-byte file is a 2 GB allocation
// and memset before the read fails), so a claim larger than what is left of
// the file is refused here first.
#include <cstdint>
#include <string>

#include <OpenEXR/ImfIO.h>

namespace ibl {

// Reads from the stream's start and leaves it there; throws ToolError naming `name`
// for an attribute larger than the rest of the file (fileBytes in all), and lets
// OpenEXR's own exceptions through for anything else it cannot read.
void checkExrAttributeSizes(Imf::IStream& stream, std::uint64_t fileBytes, const std::string& name);

}  // namespace ibl
