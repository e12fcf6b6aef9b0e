#include "render/render_stats.hpp"

#include <cstdio>
#include <fstream>

#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace ibl::render {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string statsJson(const std::vector<RenderStats>& stats) {
  std::string out = "[";
  for (std::size_t k = 0; k < stats.size(); ++k) {
    const RenderStats& s = stats[k];
    char numbers[512];
    const double rate = s.renderSeconds > 0 ? s.objectSamples / s.renderSeconds : 0;
    std::snprintf(numbers, sizeof numbers,
                  "\"spp\": %lld, \"passes\": %d, \"draws\": %d, \"render_seconds\": %.6f, \"total_seconds\": %.6f, "
                  "\"object_pixels\": %llu, \"object_samples\": %.0f, \"object_samples_per_second\": %.6g, "
                  "\"nan_count\": %llu",
                  s.spp, s.passes, s.draws, s.renderSeconds, s.totalSeconds, s.objectPixels, s.objectSamples, rate,
                  s.nanCount);
    out += std::string(k ? ",\n " : "\n ") + "{\"brdf\": " + quoted(s.brdf) + ", \"output\": " + quoted(s.output) +
           ", \"mode\": " + quoted(s.mode) + ", " + numbers + "}";
  }
  return out + "\n]\n";
}

void writeStats(const std::filesystem::path& path, const std::vector<RenderStats>& stats) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.tempPath(), std::ios::binary);
    f << statsJson(stats);
    if (!f) throw ToolError(path.string(), "cannot write the stats");
  }
  out.commit();
}

}  // namespace ibl::render
