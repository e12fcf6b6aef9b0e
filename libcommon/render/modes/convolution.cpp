#include "render/modes/convolution.hpp"

#include <cmath>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "render/background_pass.hpp"
#include "render/convolution/convolution_renderer.hpp"
#include "render/metadata_text.hpp"

namespace ibl::render {

long long ConvolutionMode::spp(const RenderSettings&, const RunFacts& facts) const {
  return facts.convolution.spp();
}

void ConvolutionMode::addOptions(CLI::App& app, RenderSettings& s, ModeOptionText& text) const {
  CLI::Option_group* group = app.add_option_group("convolution", "the convolution mode's plan and draws");
  group
      ->add_option("--convolution-definition", text["--convolution-definition"] = "auto",
                   "convolution: K x K sub-cells per texel, or auto")
      ->capture_default_str();
  group
      ->add_option("--convolution-order", text["--convolution-order"] = "luminance",
                   "convolution: linear (storage) or luminance (decreasing power)")
      ->capture_default_str();
  group
      ->add_option("--level", text["--level"] = "0",
                   "convolution: cube level N (0 = the map's own, each next halves F) or auto")
      ->capture_default_str();
  group->add_option("--level-tolerance", s.levelTolerance, "convolution, --level auto: relMSE allowed vs level 0")
      ->capture_default_str();
  group->add_flag("--strict", s.levelStrict,
                  "convolution, --level auto: fail, writing nothing, when the check of the image's cut exceeds "
                  "--level-tolerance (default: a warning)");
  group->add_option("--max-draw-ms", s.maxDrawMs,
                    "convolution: target duration of one draw (default 100 on a GPU; none on llvmpipe, where the "
                    "loop limit sizes draws)");
  group
      ->add_option("--convolution-draw-plan", text["--convolution-draw-plan"] = "blocks",
                   "convolution: blocks (each llvmpipe lane block's own texel range per draw, sized by its real "
                   "cost) or bound (texel ranges sized by the worst case)")
      ->check(CLI::IsMember({"blocks", "bound"}))
      ->capture_default_str();
  group
      ->add_option("--convolution-loop-budget", s.convolutionLoopBudget,
                   "convolution, block plan: loop iterations per lane block per draw (llvmpipe stops at 65535)")
      ->capture_default_str();
}

void ConvolutionMode::readOptions(const CLI::App& app, const ModeOptionText& text, RenderSettings& s) const {
  if (s.mode != Mode::Convolution)
    refuseOptions(app,
                  {"--convolution-definition", "--convolution-order", "--level", "--level-tolerance", "--strict",
                   "--max-draw-ms", "--convolution-draw-plan", "--convolution-loop-budget"},
                  "convolution mode");
  s.convolutionDefinition = parseConvolutionDefinition(text.at("--convolution-definition"));
  s.convolutionOrder = parseConvolutionOrder(text.at("--convolution-order"));
  s.level = parseLevel(text.at("--level"));
  s.convolutionBlockPlan = text.at("--convolution-draw-plan") == "blocks";
}

void ConvolutionMode::validate(const RenderSettings& s) const {
  if (s.convolutionDefinition < 0)
    throw ToolError("", "--convolution-definition must be auto or at least 1", kExitUsage);
  if (s.level < -1) throw ToolError("", "--level must be auto or at least 0", kExitUsage);
  if (!(s.levelTolerance > 0))
    throw ToolError("", "--level-tolerance must be a positive relMSE, got " + std::to_string(s.levelTolerance),
                    kExitUsage);
  if (s.levelStrict && s.level != -1) throw ToolError("", "--strict is for --level auto", kExitUsage);
  if (!(s.maxDrawMs > 0) && s.maxDrawMs != -1)
    throw ToolError("", "--max-draw-ms must be positive, got " + std::to_string(s.maxDrawMs), kExitUsage);
  if (s.convolutionLoopBudget < 1024 || s.convolutionLoopBudget > 65535)
    throw ToolError("",
                    "--convolution-loop-budget must be 1024 to 65535 (llvmpipe's limit), got " +
                        std::to_string(s.convolutionLoopBudget),
                    kExitUsage);
}

void ConvolutionMode::writeMetadata(Metadata& m, const RenderSettings& s, const RunFacts& f) const {
  const ConvolutionFacts& c = f.convolution;
  m["brdfibl:convolutionDefinition"] = std::to_string(c.definition);
  m["brdfibl:convolutionDefinitionByView"] = c.definitionByView;
  if (c.definitionCapped) m["brdfibl:convolutionDefinitionCapped"] = "1";
  m["brdfibl:convolutionLobeRadius"] = c.lobeRadius >= M_PI ? "all" : metadataNumber(c.lobeRadius);
  m["brdfibl:convolutionOrder"] = convolutionOrderName(s.convolutionOrder);
  m["brdfibl:convolutionLevel"] = metadataNumber(c.level);
  if (!c.cut.empty()) m["brdfibl:convolutionCut"] = c.cut;
  m["brdfibl:convolutionLevelRequest"] = s.level < 0 ? "auto" : std::to_string(s.level);
  m["brdfibl:convolutionFaceSize"] = std::to_string(c.faceSize);
  m["brdfibl:convolutionTexels"] = std::to_string(c.texels);
  m["brdfibl:texelsVisited"] = std::to_string(c.texelsVisited);
  m["brdfibl:texelsSkippedZero"] = std::to_string(c.skippedZero);
  m["brdfibl:texelsSkippedHorizon"] = std::to_string(c.skippedHorizon);
  m["brdfibl:convolutionComplete"] = c.texelsVisited == c.texels ? "1" : "0";
  m["brdfibl:texelsPerDraw"] = std::to_string(c.texelsPerDraw);
  m["brdfibl:convolutionSegments"] = std::to_string(c.segments);
  m["brdfibl:convolutionDrawPlan"] = c.drawPlan;
  m["brdfibl:convolutionDraws"] = std::to_string(c.draws);
  if (c.drawPlan == "blocks") m["brdfibl:convolutionNearTexels"] = std::to_string(c.nearTexels);
  m["brdfibl:convolutionSubdividedTexels"] = std::to_string(c.subdividedTexels);
  m["brdfibl:convolutionSubCells"] = std::to_string(c.subCells);
  m["brdfibl:convolutionFlatTexels"] = std::to_string(c.flatTexels);
  m["brdfibl:maxDrawMs"] = metadataNumber(c.maxDrawMs);
  m["brdfibl:planSeconds"] = metadataNumber(c.planSeconds);
  if (c.lobeWidth > 0) m["brdfibl:lobeWidth"] = metadataNumber(c.lobeWidth);
  if (s.level < 0) {
    m["brdfibl:levelTolerance"] = metadataNumber(s.levelTolerance);
    m["brdfibl:levelProbe"] = c.levelProbe;
    if (c.levelCheck >= 0) m["brdfibl:levelCheck"] = metadataNumber(c.levelCheck);
    if (!c.levelCheckSize.empty()) m["brdfibl:levelCheckSize"] = c.levelCheckSize;
  }
}

RenderRun ConvolutionMode::render(const ModeInputs& inputs, const brdf::CompiledBrdf& brdf,
                                  const RenderSettings& settings, const PassObserver& observer) const {
  const Image background = drawBackground(settings, inputs.mesh);
  const ConvolutionContext context{inputs.cube, background, inputs.llvmpipe, inputs.mesh, inputs.meshCone};
  return renderConvolution(context, brdf, settings, observer);
}

}  // namespace ibl::render
