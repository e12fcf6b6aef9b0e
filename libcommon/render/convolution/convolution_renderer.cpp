#include "render/convolution/convolution_renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "brdf/assembly.hpp"
#include "cli/step_timer.hpp"
#include "gl/llvmpipe_threads.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "metrics/image_metrics.hpp"
#include "render/convolution/convolution_definition.hpp"
#include "render/convolution/convolution_draw_plan.hpp"
#include "render/convolution/convolution_draws.hpp"
#include "render/convolution/convolution_pixels.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/convolution/level_plan.hpp"
#include "render/convolution/lobe_probe.hpp"
#include "render/convolution/texel_cut.hpp"
#include "render/env_rotation.hpp"
#include "render/pass_clock.hpp"
#include "render/render_program.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kRowShift = 11;  // texels per row of the table: 2^11, 3 entries each (6144 texels wide)
constexpr int kTexelsPerRow = 1 << kRowShift;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The list as an RGBA32F texture: texel k's entries at (3 (k % perRow) + e, k / perRow). Its
// height is a power of two whatever the list's length: llvmpipe compiles a shader variant per
// power-of-two-ness of a texture's sides, so the level probes and the passes share one.
gl::Texture uploadTable(const TexelList& list) {
  const std::size_t n = std::max<std::size_t>(1, list.texels.size());
  int rows = 1;
  while (static_cast<std::size_t>(rows) * kTexelsPerRow < n) rows *= 2;
  const int width = 3 * kTexelsPerRow;
  std::vector<float> data(static_cast<std::size_t>(width) * rows * 4, 0.0f);
  for (std::size_t k = 0; k < list.texels.size(); ++k) {
    // Row r of the table is GL's row r (uploaded bottom row first, as stored: no flipped copy).
    const std::size_t row = k / kTexelsPerRow, column = 3 * (k % kTexelsPerRow);
    const ConvolutionTexel& t = list.texels[k];
    const float entries[12] = {t.world[0],    t.world[1],     t.world[2], t.solidAngle, t.radiance[0], t.radiance[1],
                               t.radiance[2], t.sinHalfAngle, t.face,     t.a0,         t.b0,          t.size};
    std::copy_n(entries, 12, data.begin() + static_cast<std::ptrdiff_t>((row * width + column) * 4));
  }
  return gl::createFloatTexture2DBottomRowFirst(width, rows, 4, data.data());
}

// The definition's #defines for shaders/render/convolution.frag: only whether any band
// subdivides (K itself is a uniform), so definitions that differ in K share a program.
std::string definitionDefines(const ConvolutionDefinition& d, bool cursors) {
  std::string defines = std::string("#define IBL_CONV_CELLS ") + (d.largest() > 1 ? "1" : "0") +
                        "\n#define IBL_CONV_ROW_SHIFT " + std::to_string(kRowShift) + "\n#define IBL_CONV_VIEWS " +
                        std::to_string(kProbeViews) + "\n";
  if (cursors)
    defines += "#define IBL_CONV_CURSORS 1\n#define IBL_LANE_BLOCK_W " + std::to_string(kLaneBlockWidth) +
               "\n#define IBL_LANE_BLOCK_H " + std::to_string(kLaneBlockHeight) + "\n";
  return defines;
}

// Whether a pass set of this definition tries the block plan: some band subdivides, and the
// settings allow it (ConvolutionDrawPlan::build may still fall back to the bound).
bool triesBlockPlan(const ConvolutionDefinition& d, const RenderSettings& s) {
  return s.convolutionBlockPlan && d.largest() > 1;
}

// Rasterises a mesh at this pass set's size (the level probe's is smaller), then the block plan
// where some band subdivides: every pixel's mirror direction from the sphere's formulas or the
// mesh's G-buffer, read back once.
std::optional<ConvolutionDrawPlan> rasteriseAndPlan(const ConvolutionDefinition& d, const TexelList& list,
                                                    const RenderSettings& s, MeshGBuffer* mesh) {
  if (mesh) mesh->rasterise(s);
  if (!triesBlockPlan(d, s)) return std::nullopt;
  const std::vector<ShadingPixel> pixels =
      mesh ? meshShadingPixels(mesh->readPositions(), mesh->readNormals(), mesh->width(), mesh->height(), s)
           : sphereShadingPixels(s);
  return ConvolutionDrawPlan::build(d, list, pixels, s.width, s.height);
}

// The mode's programs of one run by their definition's #defines: the level
// probes and the final passes share one when their definitions agree (a
// compile on llvmpipe is ~0.1 s).
class ProgramCache {
 public:
  ProgramCache(const brdf::CompiledBrdf& brdf, const RenderSettings& settings) : brdf_(brdf), settings_(settings) {}
  const gl::ShaderProgram& get(const ConvolutionDefinition& d, bool cursors) {
    const std::string defines = definitionDefines(d, cursors);
    auto it = programs_.find(defines);
    if (it == programs_.end()) it = programs_.emplace(defines, buildModeProgram(brdf_, settings_, defines)).first;
    return it->second;
  }

 private:
  const brdf::CompiledBrdf& brdf_;
  const RenderSettings& settings_;
  std::map<std::string, gl::ShaderProgram> programs_;
};

// One convolution of a texel list into a target: the mode's program and its uniforms, the texel
// table, and the draw plan that cuts ranges of the list into draws (ConvolutionDraws); the
// observer side is the caller's.
class TexelPasses {
 public:
  TexelPasses(const brdf::CompiledBrdf& brdf, const RenderSettings& settings, const TexelList& list,
              const ConvolutionDefinition& definition, ProgramCache& programs, MeshGBuffer* mesh)
      : TexelPasses(brdf, settings, list, definition, programs, mesh,
                    rasteriseAndPlan(definition, list, settings, mesh)) {}

  long long size() const { return static_cast<long long>(list_.texels.size()); }
  ConvolutionDraws& draws() { return *draws_; }
  bool planned() const { return dynamic_cast<const BlockDraws*>(draws_.get()) != nullptr; }

 private:
  TexelPasses(const brdf::CompiledBrdf& brdf, const RenderSettings& settings, const TexelList& list,
              const ConvolutionDefinition& definition, ProgramCache& programs, MeshGBuffer* mesh,
              std::optional<ConvolutionDrawPlan> plan)
      : list_(list),
        program_(&programs.get(definition, plan.has_value())),
        table_(uploadTable(list)),
        brdfTextures_(brdf::uploadBrdfTextures(brdf.uploadTextures)) {
    const gl::ShaderProgram& program = *program_;
    const auto bind = [this] { bindTables(); };
    if (plan)
      draws_ = std::make_unique<BlockDraws>(program, bind, definition, list, std::move(*plan),
                                            settings.convolutionLoopBudget);
    else
      draws_ = std::make_unique<BoundDraws>(program, bind, definition, list, settings.width, settings.height);
    program.use();
    setFrameUniforms(program, settings, kCubeUnit);
    if (mesh) mesh->bind(program, kGBufferUnit);
    brdf::setParameterUniforms(program, brdf.parameters);
    brdfTextures_.bind(program);
    glUniform1i(program.uniform("ibl_uTexels"), kConvolutionTableUnit);
    glUniform1i(program.uniform("ibl_uTexelCount"), static_cast<int>(list.texels.size()));
    std::array<GLint, kProbeViews> cells{}, tests{};
    std::array<float, kProbeViews> radii{}, bandCos{}, floors{};
    for (std::size_t b = 0; b < kProbeViews; ++b) {
      cells[b] = definition.cells[b];
      tests[b] = definition.testCells[b];
      floors[b] = static_cast<float>(definition.floors[b]);
      radii[b] = static_cast<float>(std::min(4.0, definition.radii[b]));
      bandCos[b] = static_cast<float>(std::cos(kProbeViewDegrees[b] * M_PI / 180));
    }
    glUniform1iv(program.uniform("ibl_uLobeCells"), kProbeViews, cells.data());
    glUniform1fv(program.uniform("ibl_uLobeRadii"), kProbeViews, radii.data());
    glUniform1fv(program.uniform("ibl_uBandCos"), kProbeViews - 1, bandCos.data() + 1);
    glUniform1iv(program.uniform("ibl_uTestCells"), kProbeViews, tests.data());
    glUniform1fv(program.uniform("ibl_uLobeFloors"), kProbeViews, floors.data());
  }

  void bindTables() {
    program_->use();
    brdfTextures_.bind(*program_);  // a measured table (another pass object may have bound its own)
    glActiveTexture(GL_TEXTURE0 + kConvolutionTableUnit);
    glBindTexture(GL_TEXTURE_2D, table_.id());
  }

  const TexelList& list_;
  const gl::ShaderProgram* program_ = nullptr;
  gl::Texture table_;
  brdf::UploadedBrdfTextures brdfTextures_;
  std::unique_ptr<ConvolutionDraws> draws_;
};

// The shader's counts in the moments' rgb (the mode has no variance): summed over the object
// pixels into facts, and cleared.
void takeSubCellCounts(const Image& sum, Image& moments, ConvolutionFacts& facts) {
  double counts[3] = {0, 0, 0};
  for (int y = 0; y < moments.height; ++y)
    for (int x = 0; x < moments.width; ++x)
      for (int c = 0; c < 3; ++c) {
        if (sum.at(x, y, 3) > 0) counts[c] += moments.at(x, y, c);
        moments.at(x, y, c) = 0;
      }
  facts.subdividedTexels = static_cast<std::uint64_t>(std::llround(counts[0]));
  facts.subCells = static_cast<std::uint64_t>(std::llround(counts[1]));
  facts.flatTexels = static_cast<std::uint64_t>(std::llround(counts[2]));
}

NormalCone objectNormalCone(const ConvolutionContext& context, const RenderSettings& s) {
  return context.mesh ? context.meshCone : sphereNormalCone(s);
}

// The largest angle between a visible normal and its view, degrees: ortho (V = +Z) from the
// normal cone; persp, where V varies per pixel, 90.
double maxViewDegrees(const NormalCone& cone, const RenderSettings& s) {
  if (s.camera == Camera::Persp) return 90;
  const double axis = std::acos(std::clamp(glm::normalize(cone.axis).z, -1.0, 1.0));
  return std::min(90.0, (axis + cone.halfAngle) * 180 / M_PI);
}

// The whole sum at once (for the level probe): the object pixels' rgb (alpha: the count). The
// texels are split in `copies` consecutive parts, each drawn as its own image a llvmpipe tile
// apart in one target and added up here: a probe image fits in one tile, which one llvmpipe
// thread would rasterise alone.
Image convolveAll(const brdf::CompiledBrdf& brdf, const RenderSettings& settings, const TexelList& list,
                  const ConvolutionDefinition& definition, ProgramCache& programs, MeshGBuffer* mesh, int copies) {
  // The parts interleaved (part c: every copies-th texel from c on), so each holds light from all
  // over the cube and the threads finish together; consecutive ranges of a linear list are faces.
  TexelList dealt;
  if (copies > 1) {
    dealt.faceSize = list.faceSize;
    dealt.texels.reserve(list.texels.size());
    for (int c = 0; c < copies; ++c)
      for (std::size_t k = c; k < list.texels.size(); k += copies) dealt.texels.push_back(list.texels[k]);
  }
  TexelPasses passes(brdf, settings, copies > 1 ? dealt : list, definition, programs, mesh);
  ConvolutionDraws& draws = passes.draws();
  // The block plan's cursors address the blocks of one image: it keeps one copy.
  copies = passes.planned() ? 1 : static_cast<int>(std::clamp<long long>(passes.size(), 1, copies));
  const int stride = (settings.width + gl::kLlvmpipeTileSize - 1) / gl::kLlvmpipeTileSize * gl::kLlvmpipeTileSize;
  gl::FloatRenderTarget target(stride * (copies - 1) + settings.width, settings.height, 2);
  target.clear();
  // Each copy's part in ranges of a bound draw's texels, each range drawn in full.
  const long long step = draws.loopTexels();
  for (int c = 0; c < copies; ++c) {
    const long long begin = passes.size() * c / copies, last = passes.size() * (c + 1) / copies;
    long long next = begin;
    do {
      const long long end = std::min(last, next + step);
      draws.startRange(next, end);
      for (bool marks = c == 0 && next == begin; draws.drawNext(target, draws.maxDrawSize(), marks, c * stride);)
        marks = false;
      next = end;
    } while (next < last);
  }
  const Image all = target.readImage(0);
  Image sum(settings.width, settings.height, 4);
  for (int y = 0; y < sum.height; ++y)
    for (int x = 0; x < sum.width; ++x)
      for (int ch = 0; ch < 4; ++ch) {
        float v = 0;
        for (int c = 0; c < copies; ++c) v += all.at(c * stride + x, y, ch);
        sum.at(x, y, ch) = v;
      }
  return sum;
}

// CONVENTIONS' relMSE over the object pixels (count > 0) and RGB.
double objectRelMse(const Image& x, const Image& ref) {
  double sum = 0;
  long long n = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int i = 0; i < ref.width; ++i) {
      if (ref.at(i, y, 3) <= 0) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = x.at(i, y, c) - ref.at(i, y, c);
        sum += d * d / (ref.at(i, y, c) * ref.at(i, y, c) + kRelMseEpsilon);
        ++n;
      }
    }
  return n ? sum / n : 0;
}

// --verbose: each planning step's wall and CPU seconds (cli/step_timer), after a glFinish
// so the step's GPU work counts in it; without --verbose no glFinish is added.
class PlanSteps {
 public:
  explicit PlanSteps(bool verbose) : verbose_(verbose), timer_("brdf-render", verbose) {}
  void step(const std::string& what) {
    if (!verbose_) return;
    glFinish();
    timer_.step("convolution: " + what);
  }

 private:
  bool verbose_;
  StepTimer timer_;
};

// Levels 0 to `upTo` of the cube and, when upTo >= 1, their power centroids (level 0's are its
// texels' own: a cut's level-0 texels are evaluated at their centres).
void buildLevels(const CubeMap& cube, int upTo, std::vector<CubeMap>& levels, std::vector<PowerCentroids>& centroids) {
  levels.assign(1, cube);
  centroids.clear();
  if (upTo >= 1) centroids.push_back(levelZeroCentroids(cube));
  for (int l = 1; l <= upTo; ++l) {
    levels.push_back(coarserLevel(levels.back()));
    centroids.push_back(coarserCentroids(centroids.back()));
  }
}

// The cube's levels 0 to the cuts' region level and their power centroids (buildLevels), built
// on a worker thread for --level auto.
struct ProbeLevels {
  std::vector<CubeMap> levels;
  std::vector<PowerCentroids> centroids;
};

// The summed spread the cut of level `level` may keep (half steps between levels: the geometric
// mean of the two levels', or their mean where one is 0).
double cutBudget(const TexelCuts& cuts, double level) {
  const int lo = static_cast<int>(std::floor(level)), hi = std::min(lo + 1, cuts.regionLevel());
  const double a = cuts.uniformSpread(lo), b = cuts.uniformSpread(hi), t = level - lo;
  if (t == 0) return a;
  return a > 0 && b > 0 ? std::exp((1 - t) * std::log(a) + t * std::log(b)) : (1 - t) * a + t * b;
}

// "2:312 3:280" texels of the cut per cube level.
std::string cutText(const std::vector<CutTexel>& cut) {
  std::map<int, std::size_t> perLevel;
  for (const CutTexel& t : cut) ++perLevel[t.level];
  std::string text;
  for (const auto& [level, n] : perLevel)
    text += (text.empty() ? "" : " ") + std::to_string(level) + ":" + std::to_string(n);
  return text;
}

std::string levelText(double level) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", level);
  return text;
}

// The settings at another image size (the level probe's and check's).
RenderSettings resized(const RenderSettings& s, ImageSize size) {
  RenderSettings at = s;
  at.width = size.width;
  at.height = size.height;
  return at;
}

struct Plan {
  double level = 0;  // --level N; auto: the cut's level (its summed spread that level's)
  std::optional<std::vector<CutTexel>> cut;
  ConvolutionDefinition definition;
  LobeWidth lobe;  // measured under definition auto
  std::string levelProbe;
  double levelCheck = -1;  // level auto with a cut: the check's relMSE of the cut against level 0
  int checkWidth = 0, checkHeight = 0;
};

// The definitions of the plan's pass sets: --convolution-definition K, or under auto K from the
// lobe probe. Bands of views the settings' pixels do not reach stay at K = 1 (the probe render's
// are fewer), and the probe measures only the views those bands need, when first needed.
class Definitions {
 public:
  Definitions(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& s)
      : context_(context), definition_(s.convolutionDefinition) {
    if (autoK() || s.level < 0) probe_.emplace(brdf);  // level auto: the cuts' widths
  }
  bool autoK() const { return definition_ == 0; }
  LobeProbe& probe() { return *probe_; }
  // What the last at() under definition auto measured.
  const LobeWidth& lobe() const { return lobe_; }
  ConvolutionDefinition at(int level, const RenderSettings& at) {
    if (!autoK()) return uniformDefinition(definition_);
    const double maxView = maxViewDegrees(objectNormalCone(context_, at), at);
    lobe_ = probe_->upTo(maxView, context_.cube.faceSize >> level);
    return autoDefinition(lobe_, context_.cube.faceSize >> level, maxView, context_.cube.faceSize);
  }

 private:
  const ConvolutionContext& context_;
  int definition_;
  std::optional<LobeProbe> probe_;
  LobeWidth lobe_;
};

// The program the level-0 probe most likely draws with (the block plan may still fall back),
// and llvmpipe's variant of it, which it compiles at the first draw: a draw of one black texel.
void warmProbeProgram(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& probe,
                      const ConvolutionDefinition& definition, ProgramCache& programs) {
  const bool blockPlan = triesBlockPlan(definition, probe);
  programs.get(definition, blockPlan);
  if (blockPlan) return;
  TexelList black;
  black.faceSize = context.cube.faceSize;
  black.texels.push_back(ConvolutionTexel{{0, 0, 1}, 0, {0, 0, 0}, 0, 0, -1, -1, 2});
  convolveAll(brdf, probe, black, definition, programs, context.mesh, 1);
}

// The check of the cut kept (docs/convolution-accuracy.md): its relMSE against level 0, both
// rendered at `check`'s size, kLevelCheckFactor times the probe's pixels a side (no pixel centre
// of it is a probe's) or the image's own where that is smaller, so it is a finer quadrature of
// the image's, on pixels the walk never looked at.
double checkCut(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& check,
                const ConvolutionDefinition& level0, const ConvolutionDefinition& cutDefinition,
                const std::vector<CubeMap>& levels, const std::vector<PowerCentroids>& centroids,
                const std::vector<CutTexel>& cut, int copies, ProgramCache& programs) {
  const glm::dmat3 r = envToWorld(check.thetaDeg, check.phiDeg);
  const NormalCone cone = objectNormalCone(context, check);
  const int checkCopies = std::max(check.width, check.height) <= gl::kLlvmpipeTileSize ? copies : 1;
  const TexelList finest = convolutionTexels(context.cube, r, cone, ConvolutionOrder::Linear);
  const Image reference = convolveAll(brdf, check, finest, level0, programs, context.mesh, checkCopies);
  const TexelList list = convolutionTexels(levels, centroids, cut, r, cone, ConvolutionOrder::Linear);
  return objectRelMse(convolveAll(brdf, check, list, cutDefinition, programs, context.mesh, checkCopies), reference);
}

// --level auto: a cut of the texel quadtree (render/convolution/texel_cut) in place of level 0, the
// coarsest of the half-step levels 1, 1.5, ..., region whose probe render stays within tolerance /
// kLevelProbeMargin of level 0's (searchCutLevel). Under definition auto the cuts are tried (and
// rendered) at K = 1: sub-cells there integrate the lobe over a texel whose radiance is already
// averaged, and measured no closer to level 0 (docs). Where no cut is within, level 0.
Plan planLevelAuto(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& s,
                   Definitions& definitions, std::vector<CubeMap>& levels, std::vector<PowerCentroids>& centroids,
                   ProgramCache& programs, PlanSteps& steps) {
  Plan plan;
  const auto levelZero = [&] {
    plan.definition = definitions.at(0, s);  // the full image's bands
    plan.lobe = definitions.lobe();
    plan.levelCheck = 0;  // the image is level 0 itself
    return plan;
  };
  // The lobe's narrow width at every view the image reaches (coarse: a weight and a scale), the
  // probe's size and the cuts' region level (render/convolution/level_plan). Region 0 (a cube of
  // one level, or a lobe narrower than kMaxLevelProbeSize pixels resolve): level 0 without a probe.
  const LobeWidth widths = definitions.probe().coarseUpTo(maxViewDegrees(objectNormalCone(context, s), s));
  const int probeSize = levelProbeSize(s.width, s.height, s.camera, widths.width);
  const int region = cutRegionLevel(context.cube.faceSize, widths.width, probeSize);
  steps.step("lobe widths (region level " + std::to_string(region) + ", probe " + std::to_string(probeSize) + ")");
  const RenderSettings probe = resized(s, shrunkTo(s.width, s.height, probeSize));
  const glm::dmat3 r = envToWorld(s.thetaDeg, s.phiDeg);
  const NormalCone cone = objectNormalCone(context, probe);
  // Level 0's probe list, and the levels with their centroids (needed after the level-0 probe),
  // are built on worker threads (CPU only) while this one finishes the lobe probe, compiles the
  // program and has llvmpipe compile its shader variant (GL).
  std::future<TexelList> finestList;
  std::future<ProbeLevels> built;
  if (region > 0) {
    finestList = std::async(std::launch::async, [&context, r, cone] {
      return convolutionTexels(context.cube, r, cone, ConvolutionOrder::Linear);
    });
    built = std::async(std::launch::async, [&context, region] {
      ProbeLevels p;
      buildLevels(context.cube, region, p.levels, p.centroids);
      return p;
    });
  }
  const ConvolutionDefinition finestDefinition = definitions.at(0, probe);
  const LobeWidth probeLobe = definitions.lobe();
  steps.step(definitions.autoK() ? "lobe probe" : "definition");
  if (region == 0) {
    buildLevels(context.cube, 0, levels, centroids);
    return levelZero();
  }
  warmProbeProgram(context, brdf, probe, finestDefinition, programs);
  steps.step("program");
  const TexelList finest = finestList.get();
  steps.step("level 0's texel list (worker thread)");
  // llvmpipe: one part of each probe's sum per thread; a GPU spreads a small image by itself.
  const int copies = context.llvmpipe ? gl::llvmpipeThreads() : 1;
  const Image reference = convolveAll(brdf, probe, finest, finestDefinition, programs, context.mesh, copies);
  steps.step("level probe 0 (" + std::to_string(finest.texels.size()) + " texels)");
  ProbeLevels probeLists = built.get();
  levels = std::move(probeLists.levels);
  centroids = std::move(probeLists.centroids);
  steps.step("levels 0-" + std::to_string(levels.size() - 1) + " (worker thread)");
  // Persp: V within the camera's angular radius of +Z.
  const double spreadV = s.camera == Camera::Persp ? std::asin(1.0 / cameraDistance(s)) : 0.0;
  const TexelCuts cuts(levels, centroids, region, cutFloorRadiance(widths), CutWeight(widths, r, spreadV));
  steps.step("spreads");
  const ConvolutionDefinition cutDefinition = uniformDefinition(definitions.autoK() ? 1 : s.convolutionDefinition);
  // Probes the cut of half-step level n / 2 (n = 2 .. 2 region); keeps it when within.
  const auto within = [&](int n) {
    const double level = n / 2.0;
    std::vector<CutTexel> cut = cuts.cut(cutBudget(cuts, level));
    const TexelList list = convolutionTexels(levels, centroids, cut, r, cone, ConvolutionOrder::Linear);
    const double e =
        objectRelMse(convolveAll(brdf, probe, list, cutDefinition, programs, context.mesh, copies), reference);
    steps.step("level probe " + levelText(level) + " (" + std::to_string(list.texels.size()) + " texels)");
    char text[64];
    std::snprintf(text, sizeof text, "%s%s:%.3g", plan.levelProbe.empty() ? "" : " ", levelText(level).c_str(), e);
    plan.levelProbe += text;
    if (e > s.levelTolerance / kLevelProbeMargin) return false;
    plan.level = level;
    plan.cut = std::move(cut);
    plan.definition = cutDefinition;
    return true;
  };
  searchCutLevel(cuts.regionLevel(), within);
  if (!plan.cut) return levelZero();
  const RenderSettings check = resized(s, shrunkTo(s.width, s.height, kLevelCheckFactor * probeSize));
  const ConvolutionDefinition checkDefinition = definitions.at(0, check);
  plan.levelCheck =
      checkCut(context, brdf, check, checkDefinition, cutDefinition, levels, centroids, *plan.cut, copies, programs);
  plan.lobe = probeLobe;
  plan.checkWidth = check.width;
  plan.checkHeight = check.height;
  steps.step("level check " + std::to_string(check.width) + "x" + std::to_string(check.height));
  return plan;
}

// levels[l]: the cube's level l, centroids[l] its power centroids (l >= 1), as far as the plan
// needed them (buildLevels).
Plan planConvolution(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& s,
                     std::vector<CubeMap>& levels, std::vector<PowerCentroids>& centroids, ProgramCache& programs,
                     PlanSteps& steps) {
  Definitions definitions(context, brdf, s);
  if (s.level < 0) return planLevelAuto(context, brdf, s, definitions, levels, centroids, programs, steps);
  if (s.level > coarsestLevel(context.cube.faceSize)) cubeLevel(context.cube, s.level);  // the error
  Plan plan;
  plan.level = s.level;
  buildLevels(context.cube, s.level, levels, centroids);
  plan.definition = definitions.at(s.level, s);
  plan.lobe = definitions.lobe();
  return plan;
}

}  // namespace

RenderRun renderConvolution(const ConvolutionContext& context, const brdf::CompiledBrdf& brdf, const RenderSettings& s,
                            const PassObserver& observer) {
  PassClock clock;  // the plan is part of the render seconds
  std::vector<CubeMap> levels;
  std::vector<PowerCentroids> centroids;
  ProgramCache programs(brdf, s);
  PlanSteps steps(s.verbose);
  const Plan plan = planConvolution(context, brdf, s, levels, centroids, programs, steps);
  steps.step("plan (level " + levelText(plan.level) + ")");
  const glm::dmat3 r = envToWorld(s.thetaDeg, s.phiDeg);
  const int level = static_cast<int>(plan.level);
  const TexelList list =
      plan.cut ? convolutionTexels(levels, centroids, *plan.cut, r, objectNormalCone(context, s), s.convolutionOrder)
               : convolutionTexels(levels[level], r, objectNormalCone(context, s), s.convolutionOrder,
                                   level > 0 ? &centroids[level] : nullptr);
  steps.step("texel list (" + std::to_string(list.texels.size()) + " texels, " +
             convolutionOrderName(s.convolutionOrder) + " order)");
  TexelPasses passes(brdf, s, list, plan.definition, programs, context.mesh);
  steps.step("table upload and program");
  gl::FloatRenderTarget target(s.width, s.height, 2);
  target.clear();

  RenderRun run;
  ConvolutionFacts& facts = run.convolution;
  facts.level = plan.level;
  facts.cut = plan.cut ? cutText(*plan.cut) : "";
  facts.faceSize = list.faceSize;
  facts.definition = plan.definition.largest();
  facts.definitionByView = definitionText(plan.definition);
  facts.definitionCapped = plan.definition.capped;
  facts.lobeRadius = plan.definition.lobeRadius;
  facts.lobeWidth = plan.lobe.width;
  facts.levelProbe = plan.levelProbe;
  facts.levelCheck = plan.levelCheck;
  if (plan.checkWidth > 0)
    facts.levelCheckSize = std::to_string(plan.checkWidth) + "x" + std::to_string(plan.checkHeight);
  facts.texels = list.texels.size();
  facts.skippedZero = list.skippedZero;
  facts.skippedHorizon = list.skippedHorizon;
  facts.maxDrawMs = s.maxDrawMs > 0 ? s.maxDrawMs : (context.llvmpipe ? 0.0 : 100.0);
  ConvolutionDraws& draws = passes.draws();
  facts.planSeconds = clock.seconds();

  const long long total = passes.size();
  const auto read = [&] {
    Accumulation a;
    a.sum = target.readImage(0);
    a.moments = target.readImage(1);
    takeSubCellCounts(a.sum, a.moments, facts);
    a.background = context.background;
    return a;
  };
  // With a draw-time target the first draw is a short probe, timed, that sizes the others (in
  // the plan's unit: the bound's texels, the blocks' iterations per block).
  bool timing = facts.maxDrawMs > 0;
  const long long fullSize = draws.maxDrawSize(), probeSize = std::max<long long>(1, fullSize / 32);
  long long drawSize = fullSize;
  long long next = 0;
  bool marked = false;  // the draw that marks the object pixels has run
  for (int pass = 0; s.passesAuto ? (next < total || !marked) : pass < s.passes; ++pass) {
    const long long passEnd = s.passesAuto ? std::min(total, next + draws.autoPassTexels(timing ? probeSize : drawSize))
                                           : total * (pass + 1) / s.passes;
    draws.startRange(next, passEnd);
    for (bool more = true; more; marked = true) {
      if (!timing) {
        more = draws.drawNext(target, drawSize, !marked);
        continue;
      }
      glFinish();
      const auto t0 = Clock::now();
      more = draws.drawNext(target, probeSize, !marked);
      glFinish();
      timing = false;
      const double ms = std::max(1e-3, secondsSince(t0) * 1e3);
      drawSize = static_cast<long long>(std::clamp<double>(std::floor(draws.lastDrawSize() * facts.maxDrawMs / ms), 1,
                                                           static_cast<double>(fullSize)));
    }
    next = passEnd;
    run.passesDone = pass + 1;
    facts.texelsVisited = static_cast<std::uint64_t>(next);
    if (!clock.observe(observer, run.passesDone, facts.spp(), 0, read)) break;
  }
  facts.texelsPerDraw = static_cast<int>(draws.texelsPerDraw(drawSize));
  facts.segments = draws.segments();
  facts.drawPlan = draws.name();
  facts.nearTexels = static_cast<std::uint64_t>(draws.nearTexels());
  run.draws = draws.draws();
  facts.draws = run.draws;
  run.renderSeconds = clock.seconds();
  run.accumulation = read();
  return run;
}

}  // namespace ibl::render
