#include "measured/measured_brdf.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include "brdf/assembly.hpp"
#include "core/error.hpp"
#include "gl/shader_source.hpp"
#include "measured/merl_table.hpp"
#include "measured/mit_table.hpp"
#include "measured/tabulated_sampling.hpp"

namespace ibl::measured {

namespace {

void addFile(brdf::CompiledBrdf& b, const std::string& relative) {
  const gl::ShaderSource source(relative);
  b.library.insert(b.library.end(), source.chunks().begin(), source.chunks().end());
  b.shaderHashes.emplace_back(relative, brdf::hashShaderFile(relative));
}

gl::Texture merlTexture(const MerlTable& table) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_3D, t.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB32F, kMerlPhiD, kMerlThetaD, kMerlThetaH, 0, GL_RGB, GL_FLOAT, table.rgb.data());
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_3D, p, GL_NEAREST);
  for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_3D, p, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_3D, 0);
  return t;
}

gl::Texture mitTexture(const MitTable& table) {
  const MitDims& d = table.dims;
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  const long depth = long(d.thetaIn) * d.thetaOut;
  if (d.phiIn > max3d || d.phiDiff > max3d || depth > max3d)
    throw ToolError("", "the MIT table's texture (" + std::to_string(d.phiIn) + " x " + std::to_string(d.phiDiff) +
                            " x " + std::to_string(depth) + ") exceeds the driver's 3D texture size " +
                            std::to_string(max3d));
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_3D, t.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB32F, d.phiIn, d.phiDiff, static_cast<GLsizei>(depth), 0, GL_RGB, GL_FLOAT,
               table.rgb.data());
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTexParameteri(GL_TEXTURE_3D, p, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_3D, 0);
  return t;
}

brdf::CompiledBrdf loadMit(const std::string& path, const MeasuredOptions& options, bool quiet) {
  if (options.sampling == MeasuredSampling::Tabulated)
    throw ToolError(path, "--measured-sampling tabulated is for isotropic MERL tables; MIT .dat files use cosine",
                    kExitUsage);
  auto table = std::make_shared<const MitTable>(readMitFile(path));
  if (table->missing > 0 && !quiet)
    std::cerr << "note: " << path << ": " << table->missing
              << " negative (missing) entries read as 0 (docs/measured-brdfs.md)\n";
  brdf::CompiledBrdf b;
  b.measured = true;
  b.sourcePath = std::filesystem::absolute(path).lexically_normal().string();
  b.displayName = path;
  b.sourceHash = table->hash;
  b.provided.brdfLine = 1;
  b.provided.piLine = 1;
  addFile(b, "brdf/prelude.glsl");
  const MitDims& d = table->dims;
  b.library.push_back({"measured (generated)", 1,
                       "#define IBL_MIT_DIMS ivec4(" + std::to_string(d.thetaIn) + ", " + std::to_string(d.thetaOut) +
                           ", " + std::to_string(d.phiDiff) + ", " + std::to_string(d.phiIn) + ")\n"});
  addFile(b, "measured/mit.glsl");
  addFile(b, "brdf/default_sampling.glsl");
  b.library.push_back({"measured (generated)", 1, "#define IBL_BRDF_HAS_PDF 1\n"});
  b.uploadTextures = [table] {
    brdf::UploadedBrdfTextures u;
    u.textures.push_back({"ibl_uMitTable", GL_TEXTURE_3D, mitTexture(*table)});
    return u;
  };
  return b;
}

}  // namespace

MeasuredSampling parseMeasuredSampling(const std::string& name) {
  if (name == "cosine") return MeasuredSampling::Cosine;
  if (name == "tabulated") return MeasuredSampling::Tabulated;
  throw ToolError("", "--measured-sampling: unknown '" + name + "' (cosine or tabulated)", kExitUsage);
}

bool isMeasuredPath(const std::string& path) {
  const auto e = std::filesystem::path(path).extension();
  return e == ".binary" || e == ".dat";
}

brdf::CompiledBrdf loadMeasuredBrdf(const std::string& path, const MeasuredOptions& options, bool quiet) {
  if (std::filesystem::path(path).extension() == ".dat") return loadMit(path, options, quiet);
  auto table = std::make_shared<const MerlTable>(readMerlFile(path));
  if (table->missing > 0 && !quiet)
    std::cerr << "note: " << path << ": " << table->missing
              << " negative (missing) entries read as 0 (docs/measured-brdfs.md)\n";
  brdf::CompiledBrdf b;
  b.measured = true;
  b.sourcePath = std::filesystem::absolute(path).lexically_normal().string();
  b.displayName = path;
  b.sourceHash = table->hash;
  b.provided.brdfLine = 1;
  b.provided.piLine = 1;  // ibl_PI only: the measured shaders use no PI
  addFile(b, "brdf/prelude.glsl");
  addFile(b, "measured/merl.glsl");
  std::shared_ptr<const TabulatedSampling> sampling;
  if (options.sampling == MeasuredSampling::Tabulated) {
    const std::string cache = options.samplingCache.empty() ? path + ".sampling" : options.samplingCache;
    sampling = std::make_shared<const TabulatedSampling>(loadOrBuildTabulatedSampling(*table, path, cache, quiet));
    addFile(b, "measured/tabulated_sampling.glsl");
    b.provided.sampleLine = 1;
    b.provided.pdfLine = 1;
  } else {
    addFile(b, "brdf/default_sampling.glsl");
  }
  b.library.push_back({"measured (generated)", 1, "#define IBL_BRDF_HAS_PDF 1\n"});
  b.uploadTextures = [table, sampling] {
    brdf::UploadedBrdfTextures u;
    u.textures.push_back({"ibl_uMerlTable", GL_TEXTURE_3D, merlTexture(*table)});
    if (sampling) sampling->appendTextures(u);
    return u;
  };
  return b;
}

}  // namespace ibl::measured
