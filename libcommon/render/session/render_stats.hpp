#pragma once
// --stats FILE.json: one object per rendered BRDF, in a JSON array, written atomically.
// done: the settings with passes = the passes done.
#include <filesystem>
#include <string>
#include <vector>

#include "render/accumulation.hpp"
#include "render/modes/render_mode.hpp"
#include "render/render_run.hpp"

namespace ibl::render {

struct RenderStats {
  std::string brdf, output, mode;
  long long spp = 0;
  int passes = 0;
  int draws = 0;
  double renderSeconds = 0, totalSeconds = 0;
  unsigned long long objectPixels = 0;
  double objectSamples = 0;
  unsigned long long nanCount = 0;
  // Convolution only (texels < 0: another mode, left out of the JSON).
  long long texels = -1, texelsVisited = 0;
  int definition = 1;
  double level = 0;  // --level auto: the cut's (half steps)
};

// One render's stats from its run record: the mode's spp and, for the convolution's exact sum,
// its texel counts (every object pixel then evaluates spp sub-cells).
RenderStats renderStats(const RenderMode& mode, const RenderSettings& done, const RunFacts& facts, int draws,
                        const Resolved& image, std::string brdf, std::string output, double totalSeconds);

std::string statsJson(const std::vector<RenderStats>& stats);
void writeStats(const std::filesystem::path& path, const std::vector<RenderStats>& stats);

}  // namespace ibl::render
