#include "render/modes/env_is.hpp"

#include <CLI/CLI.hpp>

namespace ibl::render {

void EnvIsMode::addOptions(CLI::App& app, RenderSettings& settings, ModeOptionText& text) const {
  CLI::Option_group* group = app.add_option_group("env-is, mis", "environment sampling (env-is and mis)");
  std::string& size = text["--env-list-size"] = std::to_string(settings.envListSize);
  group
      ->add_option("--env-list-size", size,
                   "env-is, mis: environment samples drawn per draw into the list the pixels share (a power of "
                   "two in [16, 65536]; a draw takes at most this many samples per pixel)")
      ->capture_default_str();
}

void EnvIsMode::readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& settings) const {
  settings.envListSize = parseEnvListSize(text.at("--env-list-size"));
  if (!renderMode(settings.mode).usesEnvDistribution()) refuseOptions(app, {"--env-list-size"}, "env-is and mis modes");
}

void writeEnvListMetadata(Metadata& m, const RenderSettings& s) {
  // Environment samples come from a fresh list of M per draw (docs/brdf-render.md).
  m["brdfibl:envSampling"] = "list";
  m["brdfibl:envListSize"] = std::to_string(s.envListSize);
}

void EnvIsMode::writeMetadata(Metadata& m, const RenderSettings& s, const RunFacts&) const {
  writeEnvListMetadata(m, s);
}

}  // namespace ibl::render
