#pragma once
// The GPU renderer: the environment as a NEAREST cube texture (and envcdf's
// table when a mode samples it), and per BRDF and settings the passes of
// --samples samples per pixel, each split into draws under the driver's loop
// limit and added into the accumulation targets. Needs a current GL context.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "brdf/compiled_brdf.hpp"
#include "envmap/cube.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl/objects.hpp"
#include "gl/render_target.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/accumulation.hpp"
#include "render/convolution_texels.hpp"
#include "render/env_sample_list.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/mis_allocation.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// What the convolution mode did (docs/brdf-render.md, "Convolution").
struct ConvolutionFacts {
  double level = 0;                  // cube level convolved (0 = the map's own); auto: the cut's
  std::string cut;                   // auto: "level:texels ..." of the cut (render/texel_cut); "" for one level
  int faceSize = 0;                  // of that level (a cut: its finest)
  int definition = 1;                // K: K x K sub-cells per texel (the largest, near the lobe)
  std::string definitionByView;      // K per band of view angles ("0:K 45:K 75:K 85:K")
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
  double maxDrawMs = 0;    // 0: no time target (loop limit only)
  double planSeconds = 0;  // lobe probe, level probe, texel list and upload (inside renderSeconds)
  std::string levelProbe;  // "level:relMSE ..." of the cuts --level auto probed
};

// What the mis mode did about its allocation (docs/brdf-render.md, "MIS allocation").
struct MisFacts {
  double envFraction = 0.5;  // F used: n_env = ceil(F N) of a pass's N samples
  std::string probe;         // --mis-env-fraction auto: "F:relVar ..." of each candidate; "" when fixed
  double probeSeconds = 0;   // inside renderSeconds
};

struct RenderRun {
  Accumulation accumulation;
  ConvolutionFacts convolution;  // convolution mode only
  MisFacts mis;                  // mis mode only
  double renderSeconds = 0;      // first pass to glFinish after the last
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

class Renderer {
 public:
  // dist: needed for env-is and mis, ignored otherwise (may be null then).
  Renderer(const CubeMap& cube, const EnvDistribution* dist);
  // glRenderer: GL_RENDERER, to tell llvmpipe (no draw-time target by default) from a GPU.
  void setGlRenderer(std::string name) { glRenderer_ = std::move(name); }

  // The mesh every later render with settings.mesh other than "sphere" draws
  // (already in the unit sphere's frame).
  // The mesh every render draws, and its visible normals under the settings' camera.
  void setMesh(const mesh::TriangleMesh& mesh, const RenderSettings& settings);

  // With an observer, every pass ends with glFinish (so its seconds are real).
  RenderRun render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer = {}) const;

 private:
  // Everything a mode's program reads but the pass number: frame, mesh, BRDF parameters,
  // seed, environment table, light, MIS shares. Leaves the program in use.
  void bindModeInputs(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                      const RenderSettings& settings) const;
  // The sample list of settings' size (made at first use, kept while the size is the same).
  const EnvSampleList& envSampleList(const RenderSettings& settings) const;
  // One pass's iterations into target by gl::drawSplit, with ibl_uPass = pass; env-is and mis
  // draw a fresh sample list before each draw, whose iterations are at most the list's size.
  int drawSamples(const gl::FloatRenderTarget& target, const gl::ShaderProgram& program, int iterations,
                  const RenderSettings& settings, std::uint32_t pass, bool clear) const;
  // --mis-env-fraction auto: the probe images at each candidate fraction.
  MisChoice probeMisEnvFraction(const gl::ShaderProgram& program, const brdf::CompiledBrdf& brdf,
                                const RenderSettings& settings) const;

  gl::Texture cube_;
  CubeMap cubeMap_;  // the convolution reads its texels on the CPU
  std::string glRenderer_;
  std::optional<gl::EnvSamplingTextures> envTable_;
  bool envTableCompensated_ = false;  // mis keeps a BRDF sample in every pass (misEnvSamples)
  mutable std::optional<EnvSampleList> envList_;
  mutable std::optional<MeshGBuffer> mesh_;  // its G-buffer is redrawn by every render
  NormalCone meshCone_;
};

// The directional mode's light: the unit direction toward it (world).
glm::vec3 directionalLightDirection(const RenderSettings& settings);

}  // namespace ibl::render
