#pragma once
// Environment sample lists (docs/env-sampling.md, "Environment sample lists"): before every
// draw of env-is and mis, a small pass draws M independent samples from envcdf's
// distribution (shaders/env/env_sample_list.frag) into two RGBA32F textures, (world
// direction, pdfEnv) and (radiance, 0). The draw's pixels then read M-entry windows of it
// (shaders/render/lib/env_list.glsl) instead of walking the alias table and the cube at
// random: a small table that stays in cache. A pixel never takes more than M samples from
// one list (the caller splits draws at maxSamplesPerDraw()), so its samples are distinct
// entries: independent and identically distributed.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "gl/env_sampling.hpp"
#include "gl/env_walk_texture.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// "N" into a list size: a power of two in [16, 65536]; ToolError otherwise.
int parseEnvListSize(const std::string& text);

class EnvSampleList {
 public:
  // size: M, a power of two (parseEnvListSize's range).
  explicit EnvSampleList(int size);

  int size() const { return size_; }
  // The most loop iterations a draw may have: M / 64. No pixel takes an entry twice (that
  // needs <= M), and two pixels' windows of n entries at random offsets share n^2 / M
  // entries on average, so the correlation of two pixels' estimates is at most n / M = 1/64.
  int maxSamplesPerDraw() const { return std::max(1, size_ / kListShare); }
  static constexpr int kListShare = 64;

  // Draws the list of (pass, draw) for settings' seed and rotation, with the cube on cubeUnit
  // and the table bound to tableUnit. Leaves its own target bound and blending disabled:
  // the caller binds its target and program again.
  // walkUnit: the unit the sobol lists' walk takes (unread here, but its sampler must not
  // share a unit with the cube's).
  void draw(const gl::EnvSamplingTextures& table, int cubeUnit, int tableUnit, int walkUnit,
            const RenderSettings& settings, std::uint32_t pass, std::uint32_t drawFirst) const;
  // The sobol sampler's list instead: entries [base, base + M) of the render's one scrambled
  // Sobol sequence (base a multiple of M), the same for every draw that reads that block, its
  // texels drawn along the table's space-filling walk (bound to walkUnit).
  void drawSobolBlock(const gl::EnvSamplingTextures& table, const gl::EnvWalkTexture& walk, int cubeUnit, int tableUnit,
                      int walkUnit, const RenderSettings& settings, std::uint32_t base) const;

  // Binds the two textures to units firstUnit and firstUnit + 1 and sets the lookup's uniforms
  // on program (in use). A program without the lookup is left alone.
  void bind(const gl::ShaderProgram& program, int firstUnit) const;

  // The list last drawn, entry k at GL pixel (k mod width, k / width), so image row height - 1 - k / width: (world
  // direction, pdfEnv) and (radiance, 0). For tests and debugging; reads the GPU back.
  Image readDirectionPdf() const { return target_.readImage(0); }
  Image readRadiance() const { return target_.readImage(1); }
  int width() const { return 1 << widthBits_; }

 private:
  void drawList(const gl::EnvSamplingTextures& table, const gl::EnvWalkTexture* walk, int cubeUnit, int tableUnit,
                int walkUnit, const RenderSettings& settings, std::uint32_t pass, std::uint32_t drawFirst,
                std::uint32_t base) const;

  int size_;
  int widthBits_;
  gl::ShaderProgram program_;
  gl::FloatRenderTarget target_;
};

// The list of one size, made at first use and kept while the size asked for is the same; and
// the sobol lists' walk of the distribution (made by the first sobol render that needs it:
// building it costs a pass over the table, and 16 bytes a texel).
class EnvSampleListCache {
 public:
  const EnvSampleList& get(int size) {
    if (!list_ || list_->size() != size) list_.emplace(size);
    return *list_;
  }
  void prepareWalk(const EnvDistribution& dist) {
    if (!walk_) walk_.emplace(dist);
  }
  // The walk prepareWalk made (ToolError before it).
  const gl::EnvWalkTexture& walk() const;

 private:
  std::optional<EnvSampleList> list_;
  std::optional<gl::EnvWalkTexture> walk_;
};

}  // namespace ibl::render
