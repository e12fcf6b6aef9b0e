#include "render/modes/render_mode.hpp"

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "render/modes/brdf_is.hpp"
#include "render/modes/convolution.hpp"
#include "render/modes/directional.hpp"
#include "render/modes/env_is.hpp"
#include "render/modes/mis.hpp"
#include "render/modes/uniform.hpp"

namespace ibl::render {

long long RenderMode::spp(const RenderSettings& settings, const RunFacts&) const {
  return static_cast<long long>(samplesPerPass(settings)) * settings.passes;
}

void RenderMode::addOptions(CLI::App&, RenderSettings&, ModeOptionText&) const {}
void RenderMode::readOptions(const CLI::App&, const ModeOptionText&, RenderSettings&) const {}
void RenderMode::validate(const RenderSettings& settings) const {
  if (settings.passesAuto)
    throw ToolError("", "--passes auto is for the convolution mode; give a number of passes", kExitUsage);
}
void RenderMode::writeMetadata(Metadata&, const RenderSettings&, const RunFacts&) const {}

const RenderMode& renderMode(Mode mode) {
  static const UniformMode uniform;
  static const EnvIsMode envIs;
  static const BrdfIsMode brdfIs;
  static const MisMode mis;
  static const ConvolutionMode convolution;
  static const DirectionalMode directional;
  static const RenderMode* const modes[] = {&uniform, &envIs, &brdfIs, &mis, &convolution, &directional};
  return *modes[static_cast<int>(mode)];
}

void addModeOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) {
  for (std::size_t m = 0; m < modeNames().size(); ++m) renderMode(static_cast<Mode>(m)).addOptions(app, settings, text);
}

void readModeOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) {
  for (std::size_t m = 0; m < modeNames().size(); ++m)
    renderMode(static_cast<Mode>(m)).readOptions(app, text, settings);
}

void refuseOptions(const CLI::App& app, std::initializer_list<const char*> options, const std::string& who) {
  for (const char* option : options)
    if (app.count(option) > 0) throw ToolError("", std::string(option) + " is for the " + who, kExitUsage);
}

}  // namespace ibl::render
