#pragma once
// What --level auto does with the check of the image it wrote (ConvolutionFacts::levelCheck, the
// cut's relMSE against level 0 on the check's pixels; docs/convolution-accuracy.md): over
// --level-tolerance a one-line warning on stderr, or under --strict a failure before any output.
#include <string>

#include "render/render_run.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// Throws ToolError(output, ...) under --strict when the check exceeds the tolerance; else warns
// (--quiet too: it is about the result, not progress). Nothing for other modes and levels.
void enforceLevelCheck(const ConvolutionFacts& facts, const RenderSettings& s, const std::string& tool,
                       const std::string& output);

}  // namespace ibl::render
