#pragma once
// A BRDF's own textures (a measured table, its sampling distribution): the hook
// through which the renderer and --check bind them, whatever the BRDF is.
// CompiledBrdf::uploadTextures creates them on the current context; the result
// owns them and binds each to a unit from firstUnit on, setting its sampler.
#include <functional>
#include <string>
#include <vector>

#include "gl/objects.hpp"
#include "gl/program.hpp"

namespace ibl::brdf {

// Units below this are the render modes' and the checks' own (cube, env table,
// convolution texels, mesh G-buffer up to unit 5, directions); GL 4.1 gives at least 16.
inline constexpr int kBrdfTextureUnit = 8;

struct BrdfTexture {
  std::string sampler;  // the GLSL uniform, e.g. ibl_uMerlTable
  GLenum target = GL_TEXTURE_2D;
  gl::Texture texture;
};

struct UploadedBrdfTextures {
  std::vector<BrdfTexture> textures;
  // The program must be in use; samplers it does not use are skipped.
  void bind(const gl::ShaderProgram& program, int firstUnit = kBrdfTextureUnit) const {
    for (std::size_t i = 0; i < textures.size(); ++i) {
      glActiveTexture(GL_TEXTURE0 + firstUnit + static_cast<GLenum>(i));
      glBindTexture(textures[i].target, textures[i].texture.id());
      glUniform1i(program.uniform(textures[i].sampler.c_str()), firstUnit + static_cast<int>(i));
    }
    glActiveTexture(GL_TEXTURE0);
  }
};

using TextureUploader = std::function<UploadedBrdfTextures()>;

inline UploadedBrdfTextures uploadBrdfTextures(const TextureUploader& uploader) {
  return uploader ? uploader() : UploadedBrdfTextures{};
}

}  // namespace ibl::brdf
