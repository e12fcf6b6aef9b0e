#include "render/modes/directional.hpp"

#include <CLI/CLI.hpp>
#include <glm/geometric.hpp>

#include "render/metadata_text.hpp"

namespace ibl::render {

glm::vec3 directionalLightDirection(const RenderSettings& settings) {
  const auto& d = settings.lightDirection;
  return glm::vec3(glm::normalize(glm::dvec3(d[0], d[1], d[2])));
}

void DirectionalMode::addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const {
  CLI::Option_group* group = app.add_option_group("directional", "the directional mode's light");
  group->add_option("--light-dir", text["--light-dir"],
                    "directional: x,y,z toward the light, world frame (default 1,1,1)");
  group->add_option("--light-irradiance", settings.lightIrradiance,
                    "directional: irradiance on a surface facing the light (default pi)");
}

void DirectionalMode::readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const {
  if (settings.mode != Mode::Directional) refuseOptions(app, {"--light-dir", "--light-irradiance"}, "directional mode");
  const std::string& lightDir = text.at("--light-dir");
  if (!lightDir.empty()) settings.lightDirection = parseDirection("--light-dir", lightDir);
}

void DirectionalMode::writeMetadata(Metadata& m, const RenderSettings& s, const RunFacts&) const {
  const auto& d = s.lightDirection;
  m["brdfibl:lightDirection"] = metadataNumber(d[0]) + "," + metadataNumber(d[1]) + "," + metadataNumber(d[2]);
  m["brdfibl:lightIrradiance"] = metadataNumber(s.lightIrradiance);
}

void DirectionalMode::bindModeUniforms(const gl::ShaderProgram& program, const RenderSettings& settings,
                                       const MonteCarloInputs&) const {
  const glm::vec3 d = directionalLightDirection(settings);
  const float e = static_cast<float>(settings.lightIrradiance);
  glUniform3f(program.uniform("ibl_uLightDirection"), d.x, d.y, d.z);
  glUniform3f(program.uniform("ibl_uLightIrradiance"), e, e, e);
}

}  // namespace ibl::render
