#pragma once
// The EXR metadata of a render (docs/brdf-render.md lists the keys), all brdfibl:*:
// the keys every mode writes, then the mode unit's own (RenderMode::writeMetadata).
#include <cstdint>
#include <map>
#include <string>

#include "brdf/compiled_brdf.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

std::map<std::string, std::string> renderMetadata(const brdf::CompiledBrdf& brdf, const RenderSettings& settings,
                                                  const RunFacts& facts);

// 16 lower-case hex digits.
std::string hex64(std::uint64_t value);

}  // namespace ibl::render
