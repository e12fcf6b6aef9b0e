#include "render/convolution/convolution_draws.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/split_passes.hpp"
#include "render/texture_units.hpp"

namespace ibl::render {

namespace {

// --passes auto under the block plan: passes of at least this many texels (each pass restarts
// every block's walk at its first texel, so a pass costs at least one draw).
constexpr long long kBlockPlanPassTexels = 8192;

// One RGBA32I texel per lane block: its cursors for the next draw.
gl::Texture createCursorTexture(int width, int height) {
  gl::Texture tex = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, tex.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32I, width, height, 0, GL_RGBA_INTEGER, GL_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl::checkGlError("creating the convolution's cursor texture");
  return tex;
}

// A lone texel of the largest K under the block plan: the draws its sub-cell rows take.
int blockSegments(const ConvolutionDefinition& definition, long long loopBudget) {
  const int k = definition.largest();
  int test = 0;
  for (std::size_t b = 0; b < kProbeViews; ++b)
    if (definition.floors[b] > 0) test = std::max(test, definition.testCells[b]);
  const NearTexel lone{0, k, test};
  const long long rows =
      std::max<long long>(1, (loopBudget - farTexelIterations() - nearTexelIterations(lone, 0)) / (k + 2));
  return static_cast<int>((k + rows - 1) / rows);
}

}  // namespace

ConvolutionDraws::ConvolutionDraws(const gl::ShaderProgram& program, std::function<void()> bind, long long loopTexels)
    : program_(program), bind_(std::move(bind)), marksLoc_(program.uniform("ibl_uMarks")), loopTexels_(loopTexels) {}

BoundDraws::BoundDraws(const gl::ShaderProgram& program, std::function<void()> bind,
                       const ConvolutionDefinition& definition, const TexelList& list, int width, int height)
    : ConvolutionDraws(program, std::move(bind), render::texelsPerDraw(definition, list, gl::kDefaultIterationBudget)),
      texelCount_(static_cast<long long>(list.texels.size())),
      rows_(segmentRows(definition, gl::kDefaultIterationBudget)),
      segments_(render::segments(definition, gl::kDefaultIterationBudget)),
      width_(width),
      height_(height),
      offsetLoc_(program.uniform("ibl_uTexelOffset")),
      rowBeginLoc_(program.uniform("ibl_uRowBegin")),
      rowEndLoc_(program.uniform("ibl_uRowEnd")),
      originLoc_(program.uniform("ibl_uPixelOrigin")) {}

void BoundDraws::startRange(long long begin, long long end) {
  next_ = begin;
  end_ = end;
}

bool BoundDraws::drawNext(const gl::FloatRenderTarget& target, long long drawSize, bool marks,
                          std::optional<int> originX) {
  if (next_ >= end_ && !marks) return false;
  long long begin = next_;
  const long long end = std::min(end_, next_ + drawSize);
  next_ = end;
  last_ = end - begin;
  if (end == begin) begin = texelCount_;  // a draw that only marks: the shader's loop stops at once
  bind_();
  gl::SplitOptions options;
  options.firstUniform = "ibl_uFirst";
  options.countUniform = "ibl_uCount";
  options.clear = false;
  const int count = static_cast<int>(std::max<long long>(1, end - begin));
  options.budget = count;
  if (originX) {
    options.viewport = std::array<int, 4>{*originX, 0, width_, height_};
    options.flushEach = false;  // the copies' draws go to llvmpipe as one batch
  }
  glUniform2i(originLoc_, originX.value_or(0), 0);
  for (int segment = 0; segment < segments_; ++segment) {
    gl::drawSplit(target, program_, count, options, [&](const gl::IterationRange&) {
      glUniform1i(offsetLoc_, static_cast<int>(begin));
      glUniform1i(marksLoc_, marks && segment == 0 ? 1 : 0);
      glUniform1i(rowBeginLoc_, segment * rows_);
      glUniform1i(rowEndLoc_, (segment + 1) * rows_);
    });
    ++draws_;
  }
  return true;
}

BlockDraws::BlockDraws(const gl::ShaderProgram& program, std::function<void()> bind,
                       const ConvolutionDefinition& definition, const TexelList& list, ConvolutionDrawPlan plan,
                       long long loopBudget)
    : ConvolutionDraws(program, std::move(bind), render::texelsPerDraw(definition, list, gl::kDefaultIterationBudget)),
      plan_(std::move(plan)),
      loopBudget_(loopBudget),
      segments_(blockSegments(definition, loopBudget)),
      cursors_(createCursorTexture(plan_.blocksWide(), plan_.blocksHigh())) {
  program.use();
  glUniform1i(program.uniform("ibl_uCursors"), kConvolutionCursorUnit);
}

long long BlockDraws::autoPassTexels(long long) const {
  return std::max(loopTexels_, kBlockPlanPassTexels);
}

bool BlockDraws::drawNext(const gl::FloatRenderTarget& target, long long drawSize, bool marks,
                          std::optional<int> originX) {
  if (originX && *originX != 0) throw ToolError("", "internal: the block plan draws a whole target");
  const bool any = plan_.nextDraw(drawSize, cursorData_);
  if (!any && !marks) return false;
  last_ = drawSize;
  bind_();
  glActiveTexture(GL_TEXTURE0 + kConvolutionCursorUnit);
  glBindTexture(GL_TEXTURE_2D, cursors_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, plan_.blocksWide(), plan_.blocksHigh(), GL_RGBA_INTEGER, GL_INT,
                  cursorData_.data());
  glUniform1i(marksLoc_, marks ? 1 : 0);
  target.bind();
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE);
  triangle_.draw();
  glFlush();
  glDisable(GL_BLEND);
  gl::checkGlError("drawing the convolution");
  ++draws_;
  return any;
}

}  // namespace ibl::render
