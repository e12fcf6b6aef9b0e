#include "image/exr_header_check.hpp"

#include <cstring>

#include "core/error.hpp"

namespace ibl {

namespace {

constexpr std::uint32_t kExrMagic = 20000630;
constexpr std::uint32_t kMultipartFlag = 0x1000;
constexpr int kMaxNameBytes = 255;  // OpenEXR's limit with long names on (31 without)

std::uint32_t readU32(Imf::IStream& in) {
  unsigned char b[4];
  in.read(reinterpret_cast<char*>(b), 4);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// A NUL-terminated name; "" for the NUL that ends a header.
std::string readName(Imf::IStream& in, const std::string& file) {
  std::string s;
  for (char c; in.read(&c, 1), c != '\0';) {
    if (s.size() == kMaxNameBytes) throw ToolError(file, "cannot read EXR: a header name is longer than 255 bytes");
    s += c;
  }
  return s;
}

}  // namespace

void checkExrAttributeSizes(Imf::IStream& in, std::uint64_t fileBytes, const std::string& name) {
  in.seekg(0);
  if (fileBytes < 8 || readU32(in) != kExrMagic) {
    in.seekg(0);
    return;  // not an EXR file: OpenEXR says so in its own words
  }
  const bool multipart = (readU32(in) & kMultipartFlag) != 0;
  // A single-part file has one header; a multi-part file a list of them ended by an empty one.
  for (;;) {
    std::string attribute = readName(in, name);
    if (attribute.empty()) break;
    for (; !attribute.empty(); attribute = readName(in, name)) {
      readName(in, name);  // the type
      const auto size = static_cast<std::int32_t>(readU32(in));
      const std::uint64_t at = in.tellg();
      if (size < 0 || at > fileBytes || static_cast<std::uint64_t>(size) > fileBytes - at)
        throw ToolError(name, "cannot read EXR: header attribute '" + attribute + "' claims " + std::to_string(size) +
                                  " bytes, more than the file holds");
      in.seekg(at + static_cast<std::uint64_t>(size));
    }
    if (!multipart) break;
  }
  in.seekg(0);
}

}  // namespace ibl
