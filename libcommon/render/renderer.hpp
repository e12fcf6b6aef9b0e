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
#include "render/convolution/convolution_texels.hpp"
#include "render/mesh_gbuffer.hpp"
#include "render/montecarlo/env_sample_list.hpp"
#include "render/montecarlo/mis_allocation.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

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
  mutable std::optional<EnvSampleList> envList_;
  mutable std::optional<MeshGBuffer> mesh_;  // its G-buffer is redrawn by every render
  NormalCone meshCone_;
};

// The directional mode's light: the unit direction toward it (world).
glm::vec3 directionalLightDirection(const RenderSettings& settings);

}  // namespace ibl::render
