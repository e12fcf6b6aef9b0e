#include "render/render_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "render/env_rotation.hpp"

namespace ibl::render {

gl::ShaderProgram buildModeProgram(const brdf::CompiledBrdf& brdf, const RenderSettings& settings) {
  const std::string refusal = brdf::modeRefusal(modeName(settings.mode), brdf.provided, brdf.displayName);
  if (!refusal.empty()) throw ToolError("", refusal);
  std::vector<gl::SourceChunk> library = brdf.library;
  std::string defines;
  if (settings.mode == Mode::Mis) {
    if (settings.heuristic == MisHeuristic::Power) defines += "#define IBL_MIS_POWER 1\n";
    if (settings.misSampling == MisSampling::OneSample) defines += "#define IBL_MIS_ONE_SAMPLE 1\n";
  }
  if (!defines.empty()) library.push_back({"brdf-render (generated)", 1, defines});
  return brdf::buildProgram(brdf.displayName, library, modeShaderFile(settings.mode));
}

gl::ShaderProgram buildBackgroundProgram() {
  return gl::loadProgram(gl::kFullscreenVertexShader, "render/lib/background.frag");
}

int samplesPerIteration(const RenderSettings& settings) {
  return settings.mode == Mode::Mis && settings.misSampling == MisSampling::TwoSample ? 2 : 1;
}

void setFrameUniforms(const gl::ShaderProgram& program, const RenderSettings& settings, int cubeUnit) {
  glUniform2i(program.uniform("ibl_uResolution"), settings.width, settings.height);
  const double aspect = static_cast<double>(settings.width) / settings.height;
  glUniform2f(program.uniform("ibl_uHalfExtent"), static_cast<float>(kHalfHeight * aspect),
              static_cast<float>(kHalfHeight));
  const glm::mat3 r(envToWorld(settings.thetaDeg, settings.phiDeg));
  glUniformMatrix3fv(program.uniform("ibl_uEnvToWorld"), 1, GL_FALSE, glm::value_ptr(r));
  glUniform1i(program.uniform("ibl_uEnvCube"), cubeUnit);
}

}  // namespace ibl::render
