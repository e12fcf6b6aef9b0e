#pragma once
// The GPU renderer: the environment as a NEAREST cube texture (and envcdf's
// table when a mode samples it), and per BRDF and settings the passes of
// --samples samples per pixel, each split into draws under the driver's loop
// limit and added into the accumulation targets. Needs a current GL context.
#include <cstdint>
#include <functional>
#include <optional>

#include "brdf/compiled_brdf.hpp"
#include "envmap/cube.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl/objects.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/accumulation.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

struct RenderRun {
  Accumulation accumulation;
  double renderSeconds = 0;  // first pass to glFinish after the last
  int draws = 0;
  int passesDone = 0;  // fewer than settings.passes when the observer stopped it
};

// After each pass (GPU work finished): the passes done, the render seconds so far,
// and a reader of the accumulation as it stands. Returns false to stop there.
struct PassProgress {
  int passesDone = 0;
  double seconds = 0;
  std::function<Accumulation()> read;
};
using PassObserver = std::function<bool(const PassProgress&)>;

class Renderer {
 public:
  // dist: needed for env-is and mis, ignored otherwise (may be null then).
  Renderer(const CubeMap& cube, const EnvDistribution* dist);

  // The mesh every later render with settings.mesh other than "sphere" draws
  // (already in the unit sphere's frame).
  void setMesh(const mesh::TriangleMesh& mesh);

  // With an observer, every pass ends with glFinish (so its seconds are real).
  RenderRun render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer = {}) const;

 private:
  gl::Texture cube_;
  std::optional<gl::EnvSamplingTextures> envTable_;
  mutable std::optional<MeshGBuffer> mesh_;  // its G-buffer is redrawn by every render
};

// The directional mode's light: the unit direction toward it (world).
glm::vec3 directionalLightDirection(const RenderSettings& settings);

}  // namespace ibl::render
