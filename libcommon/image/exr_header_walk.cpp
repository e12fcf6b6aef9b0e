#include "image/exr_header_walk.hpp"

#include <map>

#include "core/error.hpp"

namespace ibl {

namespace {

constexpr std::uint32_t kExrMagic = 20000630;
constexpr std::size_t kMaxNameBytes = 255;  // Imf::Name::MAX_LENGTH

// Types OpenEXR reads at their own size whatever the header declares.
const std::map<std::string, std::uint64_t>& fixedSizeTypes() {
  static const std::map<std::string, std::uint64_t> sizes = {{"box2i", 16},
                                                             {"box2f", 16},
                                                             {"chromaticities", 32},
                                                             {"compression", 1},
                                                             {"deepImageState", 1},
                                                             {"double", 8},
                                                             {"envmap", 1},
                                                             {"float", 4},
                                                             {"int", 4},
                                                             {"keycode", 28},
                                                             {"lineOrder", 1},
                                                             {"m33f", 36},
                                                             {"m33d", 72},
                                                             {"m44f", 64},
                                                             {"m44d", 128},
                                                             {"rational", 8},
                                                             {"tiledesc", 9},
                                                             {"timecode", 8},
                                                             {"v2i", 8},
                                                             {"v2f", 8},
                                                             {"v2d", 16},
                                                             {"v3i", 12},
                                                             {"v3f", 12},
                                                             {"v3d", 24}};
  return sizes;
}

// The attributes every Imf::Header starts with: a file's own must have the same type.
const std::map<std::string, std::string>& predefinedTypes() {
  static const std::map<std::string, std::string> types = {
      {"channels", "chlist"},        {"compression", "compression"}, {"dataWindow", "box2i"},
      {"displayWindow", "box2i"},    {"lineOrder", "lineOrder"},     {"pixelAspectRatio", "float"},
      {"screenWindowCenter", "v2f"}, {"screenWindowWidth", "float"}};
  return types;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// What a read is for, in a refusal's words, put together only when a read fails:
// the walk runs on every input, and a message string per attribute and channel
// was most of its cost (fuzz_exr_image: allocations, each on fresh pages under ASan).
class What {
 public:
  What(const char* text) : text_(text) {}  // NOLINT: implicit from a literal, as the plain messages are
  What(const char* text, const std::string& name) : text_(text), name_(&name) {}
  What withBytes(std::uint64_t bytes) const {
    What w = *this;
    w.bytes_ = bytes;
    return w;
  }
  std::string str() const {
    std::string s = name_ ? text_ + quoted(*name_) : std::string(text_);
    if (bytes_) s += " (" + std::to_string(*bytes_) + " bytes)";
    return s;
  }

 private:
  const char* text_;
  const std::string* name_ = nullptr;
  std::optional<std::uint64_t> bytes_;
};

// Reads through an Imf::IStream without ever asking for a byte past fileBytes,
// so a short file is a ToolError here rather than OpenEXR's exception type.
class HeaderReader {
 public:
  HeaderReader(Imf::IStream& in, std::uint64_t fileBytes, const std::string& file)
      : in_(in), fileBytes_(fileBytes), file_(file) {}

  std::uint64_t pos() { return in_.tellg(); }
  std::uint64_t left() {
    const std::uint64_t p = pos();
    return p >= fileBytes_ ? 0 : fileBytes_ - p;
  }
  [[noreturn]] void fail(const std::string& what) const { throw ToolError(file_, "cannot read EXR: " + what); }
  void need(std::uint64_t n, const What& what) {
    if (n > left()) fail(what.str() + " runs past the end of the file");
  }
  void seek(std::uint64_t p) { in_.seekg(p); }
  void skip(std::uint64_t n, const What& what) {
    need(n, what);
    in_.seekg(pos() + n);
  }
  std::uint32_t u32(const What& what) {
    need(4, what);
    unsigned char b[4];
    in_.read(reinterpret_cast<char*>(b), 4);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
  }
  std::int32_t i32(const What& what) { return static_cast<std::int32_t>(u32(what)); }
  std::uint8_t u8(const What& what) {
    need(1, what);
    char c;
    in_.read(&c, 1);
    return static_cast<std::uint8_t>(c);
  }
  // A NUL-terminated name of at most 255 bytes, as Xdr::read(is, Name::MAX_LENGTH, name) reads it.
  std::string name(const What& what) {
    std::string s;
    for (char c; need(1, what), in_.read(&c, 1), c != '\0';) {
      if (s.size() == kMaxNameBytes) fail(what.str() + " is longer than 255 bytes");
      s += c;
    }
    return s;
  }

 private:
  Imf::IStream& in_;
  std::uint64_t fileBytes_;
  const std::string& file_;
};

// A chlist's entries, read by content as ChannelListAttribute::readValueFrom does.
std::vector<ExrChannelEntry> readChannelList(HeaderReader& r, const std::string& attribute) {
  std::vector<ExrChannelEntry> entries;
  for (;;) {
    ExrChannelEntry e;
    e.name = r.name(What("a channel name in ", attribute));
    if (e.name.empty()) return entries;
    const What what("channel ", e.name);
    e.type = r.i32(what);
    r.skip(4, what);  // pLinear and three reserved bytes
    e.xSampling = r.i32(what);
    e.ySampling = r.i32(what);
    entries.push_back(e);
  }
}

// Reads one attribute's value (the reader stands at its start) and returns the
// number of bytes OpenEXR consumes for it; fills `part` from the attributes that
// decide allocations.
std::uint64_t readValue(HeaderReader& r, const std::string& attribute, const std::string& type, std::uint64_t size,
                        ExrPartHeader& part) {
  const What what("header attribute ", attribute);
  const std::uint64_t start = r.pos();
  if (const auto fixed = fixedSizeTypes().find(type); fixed != fixedSizeTypes().end()) {
    r.need(fixed->second, what);
    if (attribute == "dataWindow" && type == "box2i") {
      part.dataWindow = {r.i32(what), r.i32(what), r.i32(what), r.i32(what)};
    } else if (attribute == "compression" && type == "compression") {
      part.compression = r.u8(what);
    } else if (attribute == "tiles" && type == "tiledesc") {
      ExrTileDescription t;
      t.xSize = r.u32(what);
      t.ySize = r.u32(what);
      const std::uint8_t mode = r.u8(what);
      t.levelMode = mode & 0x0f;
      t.roundingMode = mode >> 4;
      part.tiles = t;
    } else if (attribute == "chunkCount" && type == "int") {
      part.chunkCount = r.i32(what);
    }
    return fixed->second;  // its own size, whether read here or not
  }
  if (type == "chlist") {
    std::vector<ExrChannelEntry> entries = readChannelList(r, attribute);
    if (attribute == "channels")
      for (ExrChannelEntry& e : entries) part.channels[e.name] = std::move(e);
    return r.pos() - start;
  }
  if (type == "preview") {
    // PreviewImage(width, height) allocates width x height pixels of 4 bytes before reading them.
    const std::uint64_t w = r.u32(what), h = r.u32(what);
    if (h != 0 && w > r.left() / 4 / h)
      r.fail(what.str() + " is a " + std::to_string(w) + " x " + std::to_string(h) +
             " preview, more than the file holds");
    return 8 + 4 * w * h;
  }
  if (type == "idmanifest") {
    // OpenEXR 3.1 reads an 8-byte uncompressed size, then size - 4 bytes: 4 more than declared.
    return size + 4;
  }
  // Read by the declared size: string, stringvector, floatvector, and types OpenEXR
  // does not know (kept as opaque bytes).
  r.need(size, what.withBytes(size));
  if (type == "stringvector") {
    for (std::uint64_t read = 0; read < size;) {
      if (size - read < 4) r.fail(what.str() + ": a string size that overruns the attribute");
      const std::int32_t n = r.i32(what);
      read += 4;
      if (n < 0 || static_cast<std::uint64_t>(n) > size - read)
        r.fail(what.str() + ": a string of " + std::to_string(n) + " bytes in " + std::to_string(size - read) +
               " left");
      r.skip(static_cast<std::uint64_t>(n), what);
      read += static_cast<std::uint64_t>(n);
    }
    return size;
  }
  if (type == "floatvector" && size % 4 != 0) return size / 4 * 4;  // OpenEXR reads whole floats only
  if (type == "string" && attribute == "type") {
    std::string value(size, '\0');
    r.need(size, what);
    for (char& c : value) c = static_cast<char>(r.u8(what));
    part.type = value;
  }
  return size;
}

ExrPartHeader readHeader(HeaderReader& r, std::string attribute) {
  ExrPartHeader part;
  std::map<std::string, std::string> typeOf;  // the attributes read so far (predefinedTypes() besides)
  for (; !attribute.empty(); attribute = r.name("a header attribute name")) {
    const What what("header attribute ", attribute);
    const std::string type = r.name(What("the type of header attribute ", attribute));
    const std::int32_t declared = r.i32(what);
    if (declared < 0) r.fail(what.str() + " declares a negative size");
    // OpenEXR refuses a name it knows under another type ("Unexpected type for image attribute").
    const std::string* expected = nullptr;
    if (const auto read = typeOf.find(attribute); read != typeOf.end())
      expected = &read->second;
    else if (const auto predefined = predefinedTypes().find(attribute); predefined != predefinedTypes().end())
      expected = &predefined->second;
    if (expected && *expected != type)
      r.fail(what.str() + " has type " + quoted(type) + ", expected " + quoted(*expected));
    typeOf[attribute] = type;
    const std::uint64_t start = r.pos();
    const std::uint64_t consumed = readValue(r, attribute, type, static_cast<std::uint64_t>(declared), part);
    if (consumed != static_cast<std::uint64_t>(declared))
      r.fail(what.str() + " of type " + quoted(type) + " declares " + std::to_string(declared) +
             " bytes, OpenEXR reads " + std::to_string(consumed));
    r.seek(start + consumed);
  }
  return part;
}

}  // namespace

std::optional<ExrHeaders> walkExrHeaders(Imf::IStream& in, std::uint64_t fileBytes, const std::string& name) {
  HeaderReader r(in, fileBytes, name);
  r.seek(0);
  if (fileBytes < 8 || r.u32("the magic number") != kExrMagic) {
    r.seek(0);
    return std::nullopt;  // not an EXR file: OpenEXR says so in its own words
  }
  ExrHeaders headers;
  headers.version = r.u32("the version field");
  // A single-part file has one header; a multi-part file a list of them ended by an empty one.
  for (;;) {
    std::string attribute = r.name("a header attribute name");
    if (attribute.empty()) break;
    headers.parts.push_back(readHeader(r, std::move(attribute)));
    if (!(headers.version & kExrMultipartFlag)) break;
  }
  // A single-part header with no attributes is Imf::Header()'s defaults.
  if (headers.parts.empty() && !(headers.version & kExrMultipartFlag)) headers.parts.emplace_back();
  headers.end = r.pos();
  r.seek(0);
  return headers;
}

}  // namespace ibl
