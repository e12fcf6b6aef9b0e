#include "envmap/env_distribution_file.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <span>
#include <sstream>
#include <vector>

#include "core/atomic_output.hpp"
#include "core/checksum.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "envmap/alias_bounds.hpp"

namespace ibl {

static_assert(std::endian::native == std::endian::little, "the .envcdf format is little-endian");
static_assert(sizeof(AliasCell) == 16, "a cell is one RGBA32UI texel");

namespace {

constexpr std::size_t kFixedHeader = 88;
constexpr std::size_t kChecksumAt = 80;  // the 8 bytes the checksum leaves out: itself

// Every byte but the checksum's own: the fixed header before it and the names, then the table
// (core/checksum's blocks); visit sees each block of the table once hashed.
std::uint64_t fileChecksum(std::span<const char> head, std::span<const char> names, std::span<const char> table,
                           const ChecksumBlockVisitor& visit = {}) {
  std::vector<char> front(head.begin(), head.begin() + kChecksumAt);
  front.insert(front.end(), names.begin(), names.end());
  return payloadChecksum(front, table, visit);
}

template <class T>
void put(std::vector<char>& out, std::size_t offset, T value) {
  std::memcpy(out.data() + offset, &value, sizeof value);
}
template <class T>
T get(std::span<const char> in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof value);
  return value;
}

std::size_t headerBytes(std::size_t sourceBytes, std::size_t optionBytes) {
  return (kFixedHeader + sourceBytes + optionBytes + 15) / 16 * 16;
}

}  // namespace

std::string rebuildCommand(const EnvDistributionInfo& info, const std::filesystem::path& path) {
  return "envcdf build " + (info.source.empty() ? std::string("MAP") : info.source) + " -o " + path.string() +
         (info.buildOptions.empty() ? "" : " " + info.buildOptions);
}

void writeEnvDistribution(const std::filesystem::path& path, const EnvDistribution& dist) {
  const EnvDistributionInfo& info = dist.info;
  const std::size_t hb = headerBytes(info.source.size(), info.buildOptions.size());
  std::vector<char> head(hb, 0);
  std::memcpy(head.data(), kEnvCdfMagic, 8);
  put<std::uint32_t>(head, 8, kEnvCdfVersion);
  put<std::uint32_t>(head, 12, static_cast<std::uint32_t>(hb));
  put<std::uint64_t>(head, 16, info.sourceHash);
  put<std::uint32_t>(head, 24, static_cast<std::uint32_t>(info.faceSize));
  put<std::uint32_t>(head, 28, static_cast<std::uint32_t>(info.channels));
  put<std::uint32_t>(head, 32, static_cast<std::uint32_t>(info.weighting));
  put<std::uint32_t>(head, 36, info.misCompensated ? 1u : 0u);
  put<double>(head, 40, info.totalPower);
  put<double>(head, 48, info.sampledPower);
  put<double>(head, 56, info.compensationMean);
  put<std::uint64_t>(head, 64, dist.table.size());
  put<std::uint32_t>(head, 72, static_cast<std::uint32_t>(info.source.size()));
  put<std::uint32_t>(head, 76, static_cast<std::uint32_t>(info.buildOptions.size()));
  std::memcpy(head.data() + kFixedHeader, info.source.data(), info.source.size());
  std::memcpy(head.data() + kFixedHeader + info.source.size(), info.buildOptions.data(), info.buildOptions.size());
  const std::span<const char> table(reinterpret_cast<const char*>(dist.table.data()),
                                    dist.table.size() * sizeof(AliasCell));
  const std::span<const char> all(head);
  put<std::uint64_t>(head, kChecksumAt, fileChecksum(all, all.subspan(kFixedHeader), table));

  writeFileAtomically(path, {std::string_view(head.data(), head.size()), std::string_view(table.data(), table.size())},
                      "the distribution file");
}

namespace {

// What the fixed header says, checked against itself and the file's size.
struct EnvCdfHeader {
  EnvDistributionInfo info;
  std::uint32_t headerBytes = 0;  // where the table starts
  std::uint64_t cells = 0;
  std::uint32_t sourceBytes = 0, optionBytes = 0;
};

std::string rebuildHintFor(const std::string& name) {
  return "; rebuild it with `envcdf build MAP -o " + name + "` (MAP: the map it was built from)";
}

// A file that is no distribution at all may be the map itself (--cdf sky.exr): a
// rebuild over it would destroy the map, so the hint writes next to it instead.
std::string buildHintFor(const std::string& name) {
  if (std::filesystem::path(name).extension() == ".envcdf") return rebuildHintFor(name);
  std::filesystem::path cdf = name;
  cdf.replace_extension(".envcdf");
  return "; if it is the map, build its distribution with `envcdf build " + name + " -o " + cdf.string() +
         "` and give that";
}

// head: the file's first min(fileBytes, kFixedHeader) bytes.
EnvCdfHeader parseFixedHeader(std::span<const char> head, std::uint64_t fileBytes, const std::string& name) {
  const std::string rebuildHint = rebuildHintFor(name);
  // A file shorter than the magic that starts like it is only truncated (std::equal: no memcmp on an empty buffer).
  const std::span<const char> magic = head.first(std::min<std::size_t>(head.size(), 8));
  if (!std::equal(magic.begin(), magic.end(), kEnvCdfMagic))
    throw ToolError(name, "is not an envcdf distribution (wrong magic)" + buildHintFor(name));
  if (head.size() < kFixedHeader)
    throw ToolError(name,
                    "is truncated (" + std::to_string(fileBytes) + " bytes, shorter than the header)" + rebuildHint);
  const auto version = get<std::uint32_t>(head, 8);
  if (version > kEnvCdfVersion)
    throw ToolError(name, "has format version " + std::to_string(version) + ", newer than this build reads (" +
                              std::to_string(kEnvCdfVersion) + ")" + rebuildHint);
  if (version == 0) throw ToolError(name, "has format version 0, which does not exist" + rebuildHint);
  // Older versions hashed the source differently or have no checksum: say why instead.
  if (version < kEnvCdfVersion)
    throw ToolError(name, "has format version " + std::to_string(version) + ", older than this build reads (" +
                              std::to_string(kEnvCdfVersion) + ")" + rebuildHint);

  EnvCdfHeader h;
  EnvDistributionInfo& info = h.info;
  h.headerBytes = get<std::uint32_t>(head, 12);
  info.sourceHash = get<std::uint64_t>(head, 16);
  info.faceSize = static_cast<int>(get<std::uint32_t>(head, 24));
  info.channels = static_cast<int>(get<std::uint32_t>(head, 28));
  const auto weighting = get<std::uint32_t>(head, 32);
  const auto flags = get<std::uint32_t>(head, 36);
  info.totalPower = get<double>(head, 40);
  info.sampledPower = get<double>(head, 48);
  info.compensationMean = get<double>(head, 56);
  h.cells = get<std::uint64_t>(head, 64);
  h.sourceBytes = get<std::uint32_t>(head, 72), h.optionBytes = get<std::uint32_t>(head, 76);
  info.weighting = static_cast<EnvWeighting>(weighting);
  info.misCompensated = (flags & 1u) != 0;

  const std::string corrupt = "is corrupt: ";
  if (weighting > 2 || flags > 1 || info.faceSize < 1 || info.faceSize > 16384 ||
      h.headerBytes != headerBytes(h.sourceBytes, h.optionBytes) || h.cells != info.cellCount())
    throw ToolError(name, corrupt + "inconsistent header" + rebuildHint);
  const std::uint64_t expected = h.headerBytes + h.cells * sizeof(AliasCell);
  if (fileBytes < expected)
    throw ToolError(name, "is truncated (" + std::to_string(fileBytes) + " bytes of " + std::to_string(expected) + ")" +
                              rebuildHint);
  if (fileBytes > expected)
    throw ToolError(name, corrupt + std::to_string(fileBytes - expected) + " bytes after the table" + rebuildHint);
  return h;
}

// block: whole cells of a table of `cells` cells.
void checkAliases(std::span<const char> block, std::size_t cells, const std::string& name) {
  if (block.size() >= sizeof(AliasCell) && largestAlias(block.data(), block.size() / sizeof(AliasCell)) >= cells)
    throw ToolError(name, "is corrupt: an alias points outside the table" + rebuildHintFor(name));
}

// A changed bit anywhere, header, names or table, is refused before any of it is used; each
// block's aliases are checked right after its hash, while the block is in cache.
void checkChecksumAndAliases(std::span<const char> head, std::span<const char> names, std::span<const char> table,
                             const std::string& name) {
  const std::size_t cells = table.size() / sizeof(AliasCell);
  const std::uint64_t sum = fileChecksum(
      head, names, table, [&](std::size_t, std::span<const char> block) { checkAliases(block, cells, name); });
  if (sum != get<std::uint64_t>(head, kChecksumAt))
    throw ToolError(
        name, "is corrupt: its checksum does not match its contents (a damaged or edited file)" + rebuildHintFor(name));
}

// names: the headerBytes - kFixedHeader bytes after the fixed header.
void setNames(EnvCdfHeader& h, std::span<const char> names) {
  h.info.source.assign(names.data(), h.sourceBytes);
  h.info.buildOptions.assign(names.data() + h.sourceBytes, h.optionBytes);
}

void checkCells(std::span<const AliasCell> table, const std::string& name) {
  checkAliases({reinterpret_cast<const char*>(table.data()), table.size() * sizeof(AliasCell)}, table.size(), name);
}

}  // namespace

EnvDistribution readEnvDistribution(const std::filesystem::path& path) {
  const std::string name = path.string();
  const InputFile file(path, "distribution file");
  const auto fileBytes = static_cast<std::size_t>(file.size());
  std::vector<char> head(std::min(fileBytes, kFixedHeader));
  if (file.readAt(head.data(), head.size(), 0) != head.size())
    throw ToolError(name, "cannot read the distribution file: it shrank");
  EnvCdfHeader h = parseFixedHeader(head, fileBytes, name);
  std::vector<char> names(h.headerBytes - kFixedHeader);
  if (file.readAt(names.data(), names.size(), kFixedHeader) != names.size())
    throw ToolError(name, "cannot read the distribution file: it shrank");
  setNames(h, names);
  EnvDistribution dist{h.info, AliasCells::mapFile(path, h.headerBytes, h.cells)};
  checkChecksumAndAliases(
      head, names, {reinterpret_cast<const char*>(dist.table.data()), dist.table.size() * sizeof(AliasCell)}, name);
  return dist;
}

EnvDistribution parseEnvDistribution(std::span<const char> bytes, const std::string& name) {
  EnvCdfHeader h = parseFixedHeader(bytes.first(std::min(bytes.size(), kFixedHeader)), bytes.size(), name);
  const std::span<const char> names = bytes.subspan(kFixedHeader, h.headerBytes - kFixedHeader);
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // the fuzzer could not get past it to the checks below
  checkChecksumAndAliases(bytes.first(kFixedHeader), names, bytes.subspan(h.headerBytes), name);
#endif
  setNames(h, names);
  PopulatedArray<AliasCell> cells(h.cells);
  if (h.cells) std::memcpy(cells.data(), bytes.data() + h.headerBytes, h.cells * sizeof(AliasCell));
  EnvDistribution dist{h.info, AliasCells(cells)};
  checkCells(dist.table, name);
  return dist;
}

void checkDistributionMatches(const EnvDistributionInfo& info, const std::filesystem::path& path, const CubeMap& cube,
                              const std::string& mapName) {
  const std::uint64_t h = cubeHash(cube);
  if (h == info.sourceHash && cube.faceSize == info.faceSize) return;
  std::ostringstream msg;
  msg << "was built from another environment map (hash " << std::hex << info.sourceHash << ", face size " << std::dec
      << info.faceSize << "; " << mapName << " has hash " << std::hex << h << ", face size " << std::dec
      << cube.faceSize << "); rebuild it with `envcdf build " << mapName << " -o " << path.string()
      << (info.buildOptions.empty() ? "" : " " + info.buildOptions) << "`";
  throw ToolError(path.string(), msg.str());
}

EnvDistribution loadEnvDistributionFor(const std::filesystem::path& path, const CubeMap& cube,
                                       const std::string& mapName, const std::string& mode) {
  EnvDistribution dist = readEnvDistribution(path);
  checkDistributionMatches(dist.info, path, cube, mapName);
  checkDistributionForMode(dist.info, path, mode);
  return dist;
}

bool modeUsesEnvDistribution(const std::string& mode) {
  return mode == "env-is" || mode == "mis";
}

void checkDistributionForMode(const EnvDistributionInfo& info, const std::filesystem::path& path,
                              const std::string& mode) {
  if (!modeUsesEnvDistribution(mode))
    throw ToolError(path.string(), "the " + mode + " mode does not use an environment distribution");
  if (info.misCompensated && mode != "mis")
    throw ToolError(path.string(), "was built with --mis-compensation, which only the mis mode may use; for " + mode +
                                       ", rebuild it without: `envcdf build " + info.source + " -o " + path.string() +
                                       " --weight " + weightingName(info.weighting) + "`");
}

}  // namespace ibl
