#include "render/session/render_limits.hpp"

#include <algorithm>
#include <string>

#include "core/limits.hpp"
#include "render/modes/render_mode.hpp"

namespace ibl::render {

void checkRenderLimits(const RenderSettings& s) {
  namespace l = ibl::limits;
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  l::check(l::kImageSide, static_cast<std::uint64_t>(std::max(s.width, s.height)), "--resolution " + size);
  l::check(l::kRenderPixels, static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height),
           "--resolution " + size);
  const std::uint64_t perPass = static_cast<std::uint64_t>(std::max(renderMode(s.mode).samplesPerPass(s), 0));
  l::check(l::kSamplesPerPass, perPass, "--samples " + std::to_string(s.samples));
  l::check(l::kPasses, static_cast<std::uint64_t>(std::max(s.passes, 0)), "--passes " + std::to_string(s.passes));
  l::check(l::kSamplesPerPixel, perPass * static_cast<std::uint64_t>(std::max(s.passes, 0)),
           "--samples " + std::to_string(perPass) + " x --passes " + std::to_string(s.passes));
  if (s.mode == Mode::Convolution && s.convolutionDefinition > 0)
    l::check(l::kConvolutionDefinition, static_cast<std::uint64_t>(s.convolutionDefinition),
             "--convolution-definition " + std::to_string(s.convolutionDefinition));
}

}  // namespace ibl::render
