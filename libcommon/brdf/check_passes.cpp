#include "brdf/check_passes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "brdf/assembly.hpp"
#include "gl/errors.hpp"
#include "gl/texture_upload.hpp"

namespace ibl::brdf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDirectionRowWidth = 512;  // pdfAt's direction texture and target width

}  // namespace

CheckFrame viewFrame(double angleDegrees, double phi) {
  CheckFrame f;
  const double t = angleDegrees * kPi / 180;
  f.v[0] = std::sin(t) * std::cos(phi), f.v[1] = std::sin(t) * std::sin(phi), f.v[2] = std::cos(t);
  return f;
}

CheckPasses::CheckPasses(const CompiledBrdf& brdf, const CheckPassSizes& sizes)
    : sizes_(sizes),
      evalProgram_(buildProgram(brdf.displayName, brdf.library, "brdf/check/eval.frag")),
      sampleProgram_(buildProgram(brdf.displayName, brdf.library, "brdf/check/sample.frag")),
      integrateProgram_(buildProgram(brdf.displayName, brdf.library, "brdf/check/integrate.frag")),
      scanProgram_(buildProgram(brdf.displayName, brdf.library, "brdf/check/scan.frag")),
      evalTarget_(sizes.evalSide, sizes.evalSide),
      pilotTarget_(sizes.pilotSide, sizes.pilotSide),
      sampleTarget_(sizes.sampleWidth, sizes.sampleHeight),
      scanTarget_(sizes.scanWidth, sizes.scanHeight),
      textures_(uploadBrdfTextures(brdf.uploadTextures)) {  // measured tables
  glDisable(GL_BLEND);
}

// The one bind: program, parameter uniforms, frame and view, the row width that
// turns a pixel into a sample index, the seed, and the BRDF's own textures.
void CheckPasses::bind(const gl::ShaderProgram& p, const CaseBinding& c, int width) const {
  p.use();
  setParameterUniforms(p, c.values);
  glUniform3fv(p.uniform("ibl_uN"), 1, c.frame.n);
  glUniform3fv(p.uniform("ibl_uX"), 1, c.frame.x);
  glUniform3fv(p.uniform("ibl_uY"), 1, c.frame.y);
  const FloatDirection v = unitFloatDirection(c.frame.v[0], c.frame.v[1], c.frame.v[2]);
  glUniform3f(p.uniform("ibl_uV"), v[0], v[1], v[2]);
  glUniform1i(p.uniform("ibl_uWidth"), width);
  glUniform1ui(p.uniform("ibl_uSeed"), c.seed);
  textures_.bind(p);
}

std::vector<float> CheckPasses::draw(const gl::FloatRenderTarget& target) const {
  target.bind();
  triangle_.draw();
  return target.readRgba();
}

std::vector<float> CheckPasses::evaluate(const CaseBinding& c) const {
  bind(evalProgram_, c, sizes_.evalSide);
  return draw(evalTarget_);
}

std::vector<float> CheckPasses::pilot(const CaseBinding& c) const {
  bind(sampleProgram_, c, sizes_.pilotSide);
  glUniform1i(sampleProgram_.uniform("ibl_uStage"), 0);
  return draw(pilotTarget_);
}

std::vector<float> CheckPasses::sampledDirections(const CaseBinding& c) const {
  bind(sampleProgram_, c, sizes_.sampleWidth);
  glUniform1i(sampleProgram_.uniform("ibl_uStage"), 0);
  return draw(sampleTarget_);
}

CheckPasses::Samples CheckPasses::samples(const CaseBinding& c) const {
  bind(sampleProgram_, c, sizes_.sampleWidth);
  Samples s;
  glUniform1i(sampleProgram_.uniform("ibl_uStage"), 0);
  s.directions = draw(sampleTarget_);
  glUniform1i(sampleProgram_.uniform("ibl_uStage"), 1);
  s.evaluated = draw(sampleTarget_);
  return s;
}

std::vector<float> CheckPasses::pdfAt(const CaseBinding& c, const std::vector<FloatDirection>& dirs) const {
  const int width = kDirectionRowWidth, rows = static_cast<int>((dirs.size() + width - 1) / width);
  if (rows == 0) return {};
  if (rows > pdfRows_) {
    pdfRows_ = std::max(rows, 2 * pdfRows_);
    directionTexture_.emplace(gl::createFloatTexture2DBottomRowFirst(width, pdfRows_, 4, nullptr));
    pdfTarget_.emplace(width, pdfRows_);
  }
  // Pixel (x, y) of the drawn rows, GL's row 0 first both ways, holds direction y width + x; the
  // rest of the last row has w = 0 (pdf 0, never read).
  const std::size_t texels = static_cast<std::size_t>(width) * rows;
  directionTexels_.assign(4 * texels, 0.0f);
  for (std::size_t k = 0; k < dirs.size(); ++k)
    for (int i = 0; i < 3; ++i) directionTexels_[4 * k + i] = dirs[k][i], directionTexels_[4 * k + 3] = 1.0f;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, directionTexture_->id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, rows, GL_RGBA, GL_FLOAT, directionTexels_.data());
  bind(integrateProgram_, c, width);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, directionTexture_->id());
  glUniform1i(integrateProgram_.uniform("ibl_uDirections"), 0);
  pdfTarget_->bind();
  glViewport(0, 0, width, rows);
  triangle_.draw();
  pdfTexels_.resize(4 * texels);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, pdfTarget_->framebuffer());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, rows, GL_RGBA, GL_FLOAT, pdfTexels_.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl::checkGlError("evaluating pdfBRDF at " + std::to_string(dirs.size()) + " directions");
  std::vector<float> v(dirs.size());
  for (std::size_t k = 0; k < dirs.size(); ++k) v[k] = pdfTexels_[4 * k];
  return v;
}

std::vector<float> CheckPasses::scan(const CaseBinding& c, double maxThetaDegrees, double rotation) const {
  bind(scanProgram_, c, sizes_.scanWidth);
  glUniform2i(scanProgram_.uniform("ibl_uStrata"), sizes_.scanWidth, sizes_.scanHeight);
  glUniform1f(scanProgram_.uniform("ibl_uMaxTheta"), static_cast<float>(maxThetaDegrees * kPi / 180));
  glUniform1f(scanProgram_.uniform("ibl_uRotation"), static_cast<float>(rotation));
  return draw(scanTarget_);
}

}  // namespace ibl::brdf
