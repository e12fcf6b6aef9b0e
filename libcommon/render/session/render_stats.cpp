#include "render/session/render_stats.hpp"

#include <cstdio>
#include <fstream>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/json.hpp"

namespace ibl::render {

RenderStats renderStats(const RenderMode& mode, const RenderSettings& done, const RunFacts& facts, int draws,
                        const Resolved& image, std::string brdf, std::string output, double totalSeconds) {
  RenderStats s{std::move(brdf),     std::move(output), mode.name(),        mode.spp(done, facts), done.passes,   draws,
                facts.renderSeconds, totalSeconds,      image.objectPixels, image.samples,         image.nanCount};
  if (!mode.takesSamples()) {
    const ConvolutionFacts& c = facts.convolution;
    s.objectSamples = static_cast<double>(image.objectPixels) * static_cast<double>(s.spp);
    s.texels = static_cast<long long>(c.texels);
    s.texelsVisited = static_cast<long long>(c.texelsVisited);
    s.definition = c.definition;
    s.level = c.level;
  }
  return s;
}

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
    std::string convolution;
    if (s.texels >= 0) {
      char c[256];
      std::snprintf(c, sizeof c,
                    ", \"convolution_texels\": %lld, \"texels_visited\": %lld, \"convolution_definition\": %d, "
                    "\"convolution_level\": %g",
                    s.texels, s.texelsVisited, s.definition, s.level);
      convolution = c;
    }
    out += std::string(k ? ",\n " : "\n ") + "{\"brdf\": " + jsonString(s.brdf) +
           ", \"output\": " + jsonString(s.output) + ", \"mode\": " + jsonString(s.mode) + ", " + numbers +
           convolution + "}";
  }
  return out + "\n]\n";
}

void writeStats(const std::filesystem::path& path, const std::vector<RenderStats>& stats) {
  writeFileAtomically(path, {statsJson(stats)}, "the stats");
}

}  // namespace ibl::render
