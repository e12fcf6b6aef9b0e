#include "render/montecarlo/env_sample_list.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "render/env_rotation.hpp"

namespace ibl::render {

namespace {

constexpr int kMinListSize = 16, kMaxListSize = 65536;
// 64 entries per row: a square-ish texture; render/lib/env_list.glsl reads entry k at
// (k mod 64, k / 64), so this is its ibl_kEnvListWidthBits (narrower lists are one row).
constexpr int kMaxWidthBits = 6;

bool isListSize(long n) {
  return n >= kMinListSize && n <= kMaxListSize && std::has_single_bit(static_cast<unsigned long>(n));
}

}  // namespace

int parseEnvListSize(const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || !isListSize(v))
    throw ToolError("", "--env-list-size must be a power of two in [16, 65536], got '" + text + "'", kExitUsage);
  return static_cast<int>(v);
}

EnvSampleList::EnvSampleList(int size)
    : size_(size),
      widthBits_(std::min(std::countr_zero(static_cast<unsigned>(size)), kMaxWidthBits)),
      program_(gl::loadProgram(gl::kFullscreenVertexShader, "env/env_sample_list.frag")),
      target_(1 << widthBits_, size >> widthBits_, 2) {
  if (!isListSize(size))
    throw ToolError(
        "", "environment sample list of " + std::to_string(size) + " entries: not a power of two in [16, 65536]");
}

void EnvSampleList::draw(const gl::EnvSamplingTextures& table, int cubeUnit, int tableUnit, int walkUnit,
                         const RenderSettings& settings, std::uint32_t pass, std::uint32_t drawFirst) const {
  drawList(table, nullptr, cubeUnit, tableUnit, walkUnit, settings, pass, drawFirst, 0);
}

void EnvSampleList::drawSobolBlock(const gl::EnvSamplingTextures& table, const gl::EnvWalkTexture& walk, int cubeUnit,
                                   int tableUnit, int walkUnit, const RenderSettings& settings,
                                   std::uint32_t base) const {
  drawList(table, &walk, cubeUnit, tableUnit, walkUnit, settings, 0, 0, base);
}

void EnvSampleList::drawList(const gl::EnvSamplingTextures& table, const gl::EnvWalkTexture* walk, int cubeUnit,
                             int tableUnit, int walkUnit, const RenderSettings& settings, std::uint32_t pass,
                             std::uint32_t drawFirst, std::uint32_t base) const {
  glDisable(GL_BLEND);
  target_.bind();
  program_.use();
  table.bind(program_, tableUnit);
  if (walk)
    walk->bind(program_, walkUnit);
  else  // unread, but a usampler2D left on unit 0 beside the samplerCube would make the draw invalid
    glUniform1i(program_.requireUniform("ibl_uEnvWalk"), walkUnit);
  glUniform1i(program_.requireUniform("ibl_uEnvCube"), cubeUnit);
  const glm::mat3 r(envToWorld(settings.thetaDeg, settings.phiDeg));
  glUniformMatrix3fv(program_.requireUniform("ibl_uEnvToWorld"), 1, GL_FALSE, glm::value_ptr(r));
  glUniform1i(program_.requireUniform("ibl_uListWidth"), 1 << widthBits_);
  glUniform1ui(program_.requireUniform("ibl_uListPass"), pass);
  glUniform1ui(program_.requireUniform("ibl_uListDraw"), drawFirst);
  glUniform1ui(program_.requireUniform("ibl_uListSeed"), settings.seed ^ 0x656e766cu);  // "envl"
  glUniform1i(program_.requireUniform("ibl_uListSobol"), walk ? 1 : 0);
  glUniform1ui(program_.requireUniform("ibl_uListBase"), base);
  gl::FullscreenTriangle().draw();
  gl::checkGlError("drawing the environment sample list");
}

const gl::EnvWalkTexture& EnvSampleListCache::walk() const {
  if (!walk_) throw ToolError("", "the sobol environment list has no walk of the distribution (prepareWalk)");
  return *walk_;
}

void EnvSampleList::bind(const gl::ShaderProgram& program, int firstUnit) const {
  const GLint direction = program.uniform("ibl_uEnvListDirectionPdf");
  if (direction < 0) return;
  glActiveTexture(GL_TEXTURE0 + firstUnit);
  glBindTexture(GL_TEXTURE_2D, target_.texture(0));
  glActiveTexture(GL_TEXTURE0 + firstUnit + 1);
  glBindTexture(GL_TEXTURE_2D, target_.texture(1));
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(direction, firstUnit);
  glUniform1i(program.uniform("ibl_uEnvListRadiance"), firstUnit + 1);
  glUniform1ui(program.uniform("ibl_uEnvListMask"), static_cast<GLuint>(size_ - 1));
}

}  // namespace ibl::render
