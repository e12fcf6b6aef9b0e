#pragma once
// A render mode's program for one BRDF: the BRDF library, the mode's defines
// (its unit's: MIS heuristic and sampling, convolution sub-cells) and shaders/render/<mode>.frag, plus the
// uniforms every mode shares (camera, environment, rotation).
#include <string>

#include "brdf/compiled_brdf.hpp"
#include "gl/program.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// World units from the image centre to its top edge (CONVENTIONS: 1.1).
inline constexpr double kHalfHeight = 1.1;

// ToolError when the mode refuses the BRDF (mis without pdfBRDF), or the shader's mapped log.
// modeDefines: more #define lines of the mode (its unit's); shaderFile: another of the mode's
// shaders than shaders/render/<mode>.frag (mis's probe).
gl::ShaderProgram buildModeProgram(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                                   const std::string& modeDefines = {}, const std::string& shaderFile = {});

// The background pass (shaders/render/lib/background.frag).
gl::ShaderProgram buildBackgroundProgram(const RenderSettings& settings);

// Persp: the camera's distance from the origin, so the plane through the origin spans the half-height.
double cameraDistance(const RenderSettings& settings);

// Sets ibl_uResolution, ibl_uHalfExtent, ibl_uEnvToWorld and ibl_uEnvCube (= cubeUnit);
// the program must be in use. Uniforms the mode does not use are skipped.
void setFrameUniforms(const gl::ShaderProgram& program, const RenderSettings& settings, int cubeUnit);

}  // namespace ibl::render
