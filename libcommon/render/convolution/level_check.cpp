#include "render/convolution/level_check.hpp"

#include <cstdio>

#include "cli/tool_main.hpp"
#include "core/error.hpp"

namespace ibl::render {

void enforceLevelCheck(const ConvolutionFacts& facts, const RenderSettings& s, const std::string& tool,
                       const std::string& output) {
  if (s.mode != Mode::Convolution || s.level >= 0 || !(facts.levelCheck > s.levelTolerance)) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "--level auto: the cut's check (%s pixels) has relMSE %.3g against level 0, over --level-tolerance "
                "%.3g (probes: %s)",
                facts.levelCheckSize.c_str(), facts.levelCheck, s.levelTolerance, facts.levelProbe.c_str());
  if (s.levelStrict) throw ToolError(output, std::string(text) + "; --strict: no output written");
  reportNote(tool, output + ": warning: " + text);
}

}  // namespace ibl::render
