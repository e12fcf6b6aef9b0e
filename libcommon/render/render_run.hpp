#pragma once
// What a render did, as every mode reports it: the accumulation, its seconds,
// draws and passes, the mode's own facts (convolution, mis), and what a pass
// observer sees after each pass. Shared by both pass loops and the session.
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "image/image.hpp"
#include "render/accumulation.hpp"

namespace ibl::render {

// What the convolution mode did (docs/brdf-render.md, "Convolution").
struct ConvolutionFacts {
  double level = 0;              // cube level convolved (0 = the map's own); auto: the cut's
  std::string cut;               // auto: "level:texels ..." of the cut (render/convolution/texel_cut); "" for one level
  int faceSize = 0;              // of that level (a cut: its finest)
  int definition = 1;            // K: K x K sub-cells per texel (the largest, near the lobe)
  std::string definitionByView;  // K per band of view angles ("0:K 45:K 75:K 85:K")
  bool definitionCapped = false;     // auto wanted more cells than one draw allows
  double lobeRadius = 4;             // radians about the mirror direction where K applies (>= pi: everywhere)
  double lobeWidth = 0;              // radians, from the lobe probe; 0 when not measured
  std::uint64_t texels = 0;          // in the list (6 F^2 less the skipped)
  std::uint64_t skippedZero = 0;     // zero radiance
  std::uint64_t skippedHorizon = 0;  // below every visible normal's horizon
  std::uint64_t texelsVisited = 0;   // by the passes done
  int texelsPerDraw = 0;
  int segments = 1;                // draws of sub-cell rows per texel range (block plan: a lone texel of the largest K)
  std::string drawPlan = "bound";  // "blocks": each lane block's own range per draw (convolution_draw_plan)
  int draws = 0;                   // of the final passes (the level probes' not counted)
  std::uint64_t nearTexels = 0;    // block plan: texels subdivided by some lane, summed over the blocks
  // Summed over the object pixels (float-accumulated: exact to 2^24 per pixel): texels given
  // K x K, their sub-cells, texels the flat test kept at T x T.
  std::uint64_t subdividedTexels = 0, subCells = 0, flatTexels = 0;
  double maxDrawMs = 0;        // 0: no time target (loop limit only)
  double planSeconds = 0;      // lobe probe, level probe, texel list and upload (inside renderSeconds)
  std::string levelProbe;      // "level:relMSE ..." of the cuts --level auto probed
  double levelCheck = -1;      // level auto: the check's relMSE of the image's cut against level 0 (0: level 0)
  std::string levelCheckSize;  // "WxH" of the check's renders; "" when the image is level 0

  // The mode's spp, deterministic: integrand evaluations per pixel, texels visited x K^2.
  long long spp() const { return static_cast<long long>(texelsVisited) * definition * definition; }
};

// What the mis mode did about its allocation (docs/brdf-render.md, "MIS allocation").
struct MisFacts {
  double envFraction = 0.5;      // F used: n_env = ceil(F N) of a pass's N samples (per-pixel: the mean share)
  std::string probe;             // auto: "F:relVar ..." of each candidate; per-pixel: its report; "" when fixed
  double probeSeconds = 0;       // inside renderSeconds (both probes)
  std::string costModel;         // auto and per-pixel: the cost model weighed and where it came from
  long long optimalPixels = -1;  // optimal heuristic: object pixels with a non-zero a; -1 otherwise
};

struct RenderRun {
  Accumulation accumulation;
  ConvolutionFacts convolution;  // convolution mode only
  MisFacts mis;                  // mis mode only
  // Images the mode writes beside the variance with --variance, by file suffix (RenderMode::
  // varianceCompanions): mis per-pixel's ".mis-allocation.exr".
  std::map<std::string, Image> companions;
  double renderSeconds = 0;  // first pass to glFinish after the last
  int draws = 0;
  int passesDone = 0;  // fewer than settings.passes when the observer stopped it
};

// After each pass (GPU work finished): the passes done, the render seconds so far,
// and a reader of the accumulation as it stands. Returns false to stop there.
struct PassProgress {
  int passesDone = 0;
  long long spp = 0;  // samples per pixel so far (convolution: texels visited x K^2)
  double seconds = 0;
  std::function<Accumulation()> read;
};
using PassObserver = std::function<bool(const PassProgress&)>;

// The record of a run the metadata and the stats are written from: the inputs' facts, the
// image's counts and, once the run is finished, the mode's own facts.
struct RunFacts {
  std::string environment;  // the map's path
  std::uint64_t environmentHash = 0;
  std::string reconstruction;        // the cube's brdfibl:reconstruction (a lat-long map: bilinear, as converted)
  std::string cdf;                   // "" when built in memory or unused
  bool envTableCompensated = false;  // the table is MIS-compensated (misEnvSamples' rule)
  double renderSeconds = 0;
  double totalSeconds = 0;
  std::uint64_t nanCount = 0;
  std::uint64_t overflowPixels = 0;  // Resolved::overflowPixels
  std::uint64_t sanitizedTexels = 0;
  std::string glRenderer;
  ConvolutionFacts convolution;  // convolution mode only
  MisFacts mis;                  // mis mode only
  bool misKnown = false;         // mis holds the run's facts (a checkpoint's image does not know them yet)
  // Meshes only: triangles drawn, where the normals and tangents came from.
  std::size_t meshTriangles = 0;
  bool meshNormalsComputed = false;
  bool meshTangentsFromUvs = false;
};

}  // namespace ibl::render
