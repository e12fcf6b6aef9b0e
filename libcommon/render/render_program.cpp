#include "render/render_program.hpp"

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "render/env_rotation.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

namespace {

std::string cameraDefines(const RenderSettings& settings) {
  return std::string(settings.camera == Camera::Persp ? "#define IBL_CAMERA_PERSP 1\n" : "") +
         (usesMesh(settings) ? "#define IBL_MESH 1\n" : "");
}

}  // namespace

double cameraDistance(const RenderSettings& settings) {
  return kHalfHeight / std::tan(settings.fovDeg * M_PI / 360.0);
}

gl::ShaderProgram buildModeProgram(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                                   const std::string& modeDefines, const std::string& shaderFile) {
  const std::string refusal = brdf::modeRefusal(modeName(settings.mode), brdf.provided, brdf.displayName);
  if (!refusal.empty()) throw ToolError("", refusal);
  std::vector<gl::SourceChunk> library = brdf.library;
  std::string defines = cameraDefines(settings);
  if (settings.sampler == Sampler::Sobol) defines += "#define IBL_SAMPLER_SOBOL 1\n";
  defines += modeDefines;
  if (!defines.empty()) library.push_back({"brdf-render (generated)", 1, defines});
  return brdf::buildProgram(brdf.displayName, library, shaderFile.empty() ? modeShaderFile(settings.mode) : shaderFile);
}

gl::ShaderProgram buildBackgroundProgram(const RenderSettings& settings) {
  gl::ShaderSource fragment;
  const std::string defines = cameraDefines(settings);
  if (!defines.empty()) fragment.addText("brdf-render (generated)", 1, defines);
  fragment.addFile("render/lib/background.frag");
  return gl::ShaderProgram(
      "render/lib/background.frag",
      {{GL_VERTEX_SHADER, gl::ShaderSource(gl::kFullscreenVertexShader)}, {GL_FRAGMENT_SHADER, fragment}});
}

void setFrameUniforms(const gl::ShaderProgram& program, const RenderSettings& settings, int cubeUnit) {
  glUniform2i(program.uniform("ibl_uResolution"), settings.width, settings.height);
  const double aspect = static_cast<double>(settings.width) / settings.height;
  glUniform2f(program.uniform("ibl_uHalfExtent"), static_cast<float>(kHalfHeight * aspect),
              static_cast<float>(kHalfHeight));
  const glm::mat3 r(envToWorld(settings.thetaDeg, settings.phiDeg));
  glUniformMatrix3fv(program.uniform("ibl_uEnvToWorld"), 1, GL_FALSE, glm::value_ptr(r));
  glUniform1i(program.uniform("ibl_uEnvCube"), cubeUnit);
  glUniform1f(program.uniform("ibl_uCameraDistance"), static_cast<float>(cameraDistance(settings)));
  // accumulate.glsl's squares: unshifted until runMonteCarloPasses has drawn the shifts, their
  // samplers on units of their own in every mode (a sampler2D left on the cube's unit would not draw).
  glUniform1i(program.uniform("ibl_uShift"), kShiftUnit);
  glUniform1i(program.uniform("ibl_uShiftBrdf"), kShiftUnit + 1);
  glUniform1i(program.uniform("ibl_uShifted"), 0);
}

}  // namespace ibl::render
