#pragma once
// The GPU renderer: the environment as a NEAREST cube texture (and envcdf's
// table when a mode samples it), the mesh when there is one, and per BRDF and
// settings one render by the mode's unit (render/modes). Needs a current GL context.
#include <optional>
#include <string>

#include "brdf/compiled_brdf.hpp"
#include "envmap/cube.hpp"
#include "envmap/env_distribution.hpp"
#include "gl/env_sampling.hpp"
#include "gl/objects.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/montecarlo/env_sample_list.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

class Renderer {
 public:
  // dist: needed for env-is and mis, ignored otherwise (may be null then). Kept: the first
  // sobol render of those modes builds its environment walk from it, so it outlives the renderer.
  Renderer(const CubeMap& cube, const EnvDistribution* dist);
  // glRenderer: GL_RENDERER, to tell llvmpipe (no draw-time target by default) from a GPU.
  void setGlRenderer(std::string name) { glRenderer_ = std::move(name); }

  // The mesh every render with settings.mesh other than "sphere" draws (already in the unit
  // sphere's frame), and its visible normals under the settings' camera.
  void setMesh(const mesh::TriangleMesh& mesh, const RenderSettings& settings);

  // With an observer, every pass ends with glFinish (so its seconds are real).
  RenderRun render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                   const PassObserver& observer = {}) const;

 private:
  gl::Texture cube_;
  CubeMap cubeMap_;  // the convolution reads its texels on the CPU
  const EnvDistribution* dist_;
  std::string glRenderer_;
  std::optional<gl::EnvSamplingTextures> envTable_;
  bool envTableCompensated_ = false;  // mis keeps a BRDF sample in every pass (misEnvSamples)
  mutable EnvSampleListCache envList_;
  mutable std::optional<MeshGBuffer> mesh_;  // its G-buffer is redrawn by every render
  NormalCone meshCone_;
};

}  // namespace ibl::render
