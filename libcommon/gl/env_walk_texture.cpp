#include "gl/env_walk_texture.hpp"

#include <algorithm>
#include <bit>
#include <string>

#include "envmap/env_walk.hpp"
#include "gl/errors.hpp"

namespace ibl::gl {

namespace {
constexpr int kMaxWidthBits = 12;  // 4096 entries a row: 25M entries (F = 2048) are 6144 rows
}

EnvWalkTexture::EnvWalkTexture(const EnvDistribution& dist) : texture_(Texture::create()) {
  std::vector<EnvWalkEntry> walk = dist.info.uniformFallback()
                                       ? std::vector<EnvWalkEntry>{EnvWalkEntry{}}
                                       : buildEnvWalk({dist.table.data(), dist.table.size()}, dist.info.faceSize);
  count_ = static_cast<unsigned>(walk.size());
  guideBits_ = envWalkGuideBits(walk.size());
  const std::vector<std::uint32_t> guide = buildEnvWalkGuide(walk, guideBits_);
  for (std::size_t j = 0; j < guide.size(); j += 4) {
    EnvWalkEntry packed{};
    for (std::size_t c = 0; c < 4 && j + c < guide.size(); ++c) packed[c] = guide[j + c];
    walk.push_back(packed);
  }
  widthBits_ = std::min(kMaxWidthBits, static_cast<int>(std::bit_width(walk.size())) - 1);
  const int width = 1 << widthBits_;
  const int height = static_cast<int>((walk.size() + width - 1) / width);
  walk.resize(std::size_t(width) * height, EnvWalkEntry{});  // the last row's tail is never read
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, width, height, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, walk.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  checkGlError("creating the " + std::to_string(width) + "x" + std::to_string(height) + " environment walk texture");
}

void EnvWalkTexture::bind(const ShaderProgram& program, int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.requireUniform("ibl_uEnvWalk"), unit);
  glUniform1ui(program.requireUniform("ibl_uEnvWalkCount"), count_);
  glUniform1i(program.requireUniform("ibl_uEnvWalkWidthBits"), widthBits_);
  glUniform1i(program.requireUniform("ibl_uEnvWalkGuideBits"), guideBits_);
}

}  // namespace ibl::gl
