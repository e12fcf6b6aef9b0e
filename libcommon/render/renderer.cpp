#include "render/renderer.hpp"

#include "core/error.hpp"
#include "render/modes/render_mode.hpp"
#include "render/radiance_cube.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

Renderer::Renderer(const CubeMap& cube, const EnvDistribution* dist)
    : cube_(uploadRadianceCube(cube, dist)), cubeMap_(cube), dist_(dist) {
  if (dist) envTable_.emplace(*dist);
  envTableCompensated_ = dist && dist->info.misCompensated;
}

void Renderer::setMesh(const mesh::TriangleMesh& mesh, const RenderSettings& settings) {
  mesh_.emplace(mesh);
  meshCone_ = meshNormalCone(mesh, settings);
}

RenderRun Renderer::render(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                           const PassObserver& observer) const {
  const RenderMode& mode = renderMode(settings.mode);
  validate(settings);
  mode.validate(settings);
  if (mode.usesEnvDistribution() && !envTable_)
    throw ToolError("", "the " + mode.name() + " mode needs an environment distribution");
  if (usesMesh(settings) && !mesh_) throw ToolError(settings.mesh, "no mesh was loaded for this render");
  if (settings.sampler == Sampler::Sobol && mode.usesEnvDistribution()) envList_.prepareWalk(*dist_);
  glActiveTexture(GL_TEXTURE0 + kCubeUnit);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube_.id());
  const ModeInputs inputs{cubeMap_,
                          envTable_ ? &*envTable_ : nullptr,
                          envTableCompensated_,
                          envList_,
                          usesMesh(settings) ? &*mesh_ : nullptr,
                          meshCone_,
                          glRenderer_.find("llvmpipe") != std::string::npos};
  return mode.render(inputs, brdf, settings, observer);
}

}  // namespace ibl::render
