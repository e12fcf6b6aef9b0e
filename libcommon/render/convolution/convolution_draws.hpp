#pragma once
// The convolution's two ways of cutting a texel range into draws under llvmpipe's loop limit
// (docs/convolution.md, "Passes and draws"), behind one interface: the bound plan (as many
// texels per draw as the largest K allows at every pixel, in segments of sub-cell rows) and the
// block plan (render/convolution/convolution_draw_plan: every lane block walks the list on its
// own). Both draw the mode's program, which the caller set up; bind() puts its texel table and
// BRDF textures in place before each draw. Needs a current GL context.
#include <functional>
#include <optional>

#include "gl/fullscreen.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "render/convolution/convolution_definition.hpp"
#include "render/convolution/convolution_draw_plan.hpp"

namespace ibl::render {

class ConvolutionDraws {
 public:
  virtual ~ConvolutionDraws() = default;
  virtual const char* name() const = 0;  // brdfibl:convolutionDrawPlan
  // The most one draw may take, in the plan's unit: the bound's, texels; the blocks', loop
  // iterations per lane block (--convolution-loop-budget).
  virtual long long maxDrawSize() const = 0;
  // --passes auto: the texels of a pass whose draws take drawSize.
  virtual long long autoPassTexels(long long drawSize) const = 0;
  // brdfibl:texelsPerDraw after draws of drawSize.
  virtual long long texelsPerDraw(long long drawSize) const = 0;
  virtual long long nearTexels() const = 0;  // brdfibl:convolutionNearTexels
  virtual int segments() const = 0;          // brdfibl:convolutionSegments
  // Texels [begin, end) next, from their first sub-cell row.
  virtual void startRange(long long begin, long long end) = 0;
  // The range's next draw, of at most drawSize; marks: this draw counts the object pixels (one
  // draw of a run must; drawn even when the range is done). originX: draw the image into the
  // target's columns from originX on (the level probe's copies; the bound plan only). False, and
  // no draw unless marks, when the range was done.
  virtual bool drawNext(const gl::FloatRenderTarget& target, long long drawSize, bool marks,
                        std::optional<int> originX = std::nullopt) = 0;
  // What the last draw took, in drawSize's unit (what a timed draw measured).
  virtual long long lastDrawSize() const = 0;
  // Texels one draw may take at the largest K under the loop limit (the bound plan's draw).
  long long loopTexels() const { return loopTexels_; }
  int draws() const { return draws_; }

 protected:
  ConvolutionDraws(const gl::ShaderProgram& program, std::function<void()> bind, long long loopTexels);
  const gl::ShaderProgram& program_;
  std::function<void()> bind_;
  GLint marksLoc_;
  long long loopTexels_;
  int draws_ = 0;
};

class BoundDraws final : public ConvolutionDraws {
 public:
  BoundDraws(const gl::ShaderProgram& program, std::function<void()> bind, const ConvolutionDefinition& definition,
             const TexelList& list, int width, int height);
  const char* name() const override { return "bound"; }
  long long maxDrawSize() const override { return loopTexels_; }
  long long autoPassTexels(long long drawSize) const override { return drawSize; }
  long long texelsPerDraw(long long drawSize) const override { return drawSize; }
  long long nearTexels() const override { return 0; }
  int segments() const override { return segments_; }
  void startRange(long long begin, long long end) override;
  bool drawNext(const gl::FloatRenderTarget& target, long long drawSize, bool marks,
                std::optional<int> originX = std::nullopt) override;
  long long lastDrawSize() const override { return last_; }

 private:
  long long texelCount_;
  int rows_, segments_;  // sub-cell rows per segment, segments per texel range
  int width_, height_;   // the image's pixels
  long long next_ = 0, end_ = 0, last_ = 0;
  GLint offsetLoc_, rowBeginLoc_, rowEndLoc_, originLoc_;
};

class BlockDraws final : public ConvolutionDraws {
 public:
  // loopBudget: --convolution-loop-budget, the iterations a lane block may spend in one draw.
  BlockDraws(const gl::ShaderProgram& program, std::function<void()> bind, const ConvolutionDefinition& definition,
             const TexelList& list, ConvolutionDrawPlan plan, long long loopBudget);
  const char* name() const override { return "blocks"; }
  long long maxDrawSize() const override { return loopBudget_; }
  long long autoPassTexels(long long drawSize) const override;
  long long texelsPerDraw(long long) const override { return plan_.widestDraw(); }
  long long nearTexels() const override { return plan_.nearCount(); }
  int segments() const override { return segments_; }
  void startRange(long long begin, long long end) override { plan_.startRange(begin, end); }
  bool drawNext(const gl::FloatRenderTarget& target, long long drawSize, bool marks,
                std::optional<int> originX = std::nullopt) override;
  long long lastDrawSize() const override { return last_; }

 private:
  ConvolutionDrawPlan plan_;
  long long loopBudget_, last_ = 0;
  int segments_;  // the draws a lone texel of the largest K takes
  gl::Texture cursors_;
  std::vector<int> cursorData_;
  gl::FullscreenTriangle triangle_;
};

}  // namespace ibl::render
