#pragma once
// brdf-render's settings against core/limits, before any GL object exists:
// image side and pixels, samples per pass, passes and samples per pixel.
#include "render/render_settings.hpp"

namespace ibl::render {

// ToolError (usage exit) naming the option when a setting is above its limit
// and --allow-huge was not given.
void checkRenderLimits(const RenderSettings& settings);

}  // namespace ibl::render
