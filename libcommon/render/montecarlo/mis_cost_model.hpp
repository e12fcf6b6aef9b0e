#pragma once
// What mis's auto and per-pixel allocations weigh a sample's variance against (docs/mis.md,
// "Costs"): the cost of one pass's sample per pixel in a fixed unit, an environment sample of the
// mis program. A model, never a timer, so that an image depends on its seed and model only. It is
// --mis-cost's, or the one stored for the GL driver in calibration/mis-cost.txt (bench/mis_cost.sh
// measures it), or the built-in default.
#include <string>
#include <string_view>

namespace ibl::render {

struct MisSampleCost {
  double env = 1;   // an environment sample of the mis program (the unit)
  double brdf = 3;  // a BRDF sample of the mis program
  // A sample of the single techniques' own programs (env-is's and brdf-is's), which per-pixel mis
  // renders with when every pixel takes one technique: no second loop, fewer targets.
  double envProgram = 1;
  double brdfProgram = 3;
  // Per sample of a mis pass with a share F of environment samples.
  double at(double fraction) const { return fraction * env + (1 - fraction) * brdf; }
  std::string report() const;  // "env=1 brdf=3 env-is=1 brdf-is=3"
};
inline constexpr MisSampleCost kMisSampleCost{};

// --mis-cost's text: "C" (a BRDF sample's cost; each program costs its mis end) or
// "brdf=C[,env-is=E][,brdf-is=B]" (env-is defaults to 1, brdf-is to C), each in [0.01, 100];
// ToolError (usage) otherwise.
MisSampleCost parseMisCost(const std::string& text);

struct MisCostModel {
  MisSampleCost cost;
  std::string source;  // "--mis-cost", "calibration/mis-cost.txt: PATTERN" or "built-in default"
  std::string report() const { return cost.report() + " (" + source + ")"; }
};

// The stored model for a GL_RENDERER string: the first line of the data folder's
// calibration/mis-cost.txt whose pattern the renderer contains ("*" matches every renderer);
// the built-in default when none matches. A line that does not parse is a ToolError naming it.
MisCostModel storedMisCost(std::string_view renderer);

}  // namespace ibl::render
