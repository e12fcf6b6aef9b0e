#pragma once
// The BRDF library: the GLSL every shader hosting a user's BRDF starts with.
// Layout, in order (docs/brdf-format.md):
//   1. shaders/brdf/prelude.glsl   #version, ibl_PI, ibl_basis (all ours prefixed ibl_)
//   2. one `uniform <type> <name>;` per parameter, numbered at its .brdf line
//   3. shaders/brdf/provide_pi.glsl, only when the user's code declares no global PI
//   4. the user's ::begin shader and ::begin sampling blocks, at their own lines
//   5. shaders/brdf/default_sampling.glsl when the file has no sampleBRDF
//   6. `#define IBL_BRDF_HAS_PDF` when pdfBRDF exists (always, unless the file
//      has a sampleBRDF without pdfBRDF)
// A render mode's fragment shader is these chunks followed by its main file.
#include <map>
#include <string>
#include <vector>

#include "brdf/brdf_file.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"

namespace ibl::brdf {

// Which functions the user's file defines, and where.
struct Provided {
  int brdfLine = 0;    // line of `BRDF`, never 0 once analysed
  int sampleLine = 0;  // 0: not provided (the default cosine sampler is used)
  int pdfLine = 0;
  int piLine = 0;  // 0: PI is provided by us
  bool hasSampler() const { return sampleLine > 0; }
  bool hasPdf() const { return pdfLine > 0 || sampleLine == 0; }  // the default sampler has its pdf
};

// Throws `file:line: ...` when there is no BRDF function, or a pdfBRDF without a sampleBRDF.
Provided analyse(const BrdfFile& file);

struct Library {
  std::vector<gl::SourceChunk> chunks;
  std::vector<std::string> shaderFiles;  // files under shaders/ it was built from (for the cache hash)
};

Library assembleLibrary(const BrdfFile& file, const Provided& provided);

// The library chunks followed by a main file under shaders/ (a render mode or a check pass).
gl::ShaderSource fragmentSource(const std::vector<gl::SourceChunk>& library, const std::string& mainFile);

// A full-screen program: gl/fullscreen.vert and fragmentSource(library, mainFile).
gl::ShaderProgram buildProgram(const std::string& brdfName, const std::vector<gl::SourceChunk>& library,
                               const std::string& mainFile);

// Sets every parameter's uniform to its value (the program must be in use).
// Uniforms the driver optimised away are skipped.
void setParameterUniforms(const gl::ShaderProgram& program, const std::vector<Parameter>& parameters);

// Render-mode main files present under shaders/render/ (e.g. "render/mis.frag"), sorted.
std::vector<std::string> renderModeFiles();

// Why a mode cannot use this BRDF, or "" when it can (mis needs pdfBRDF).
std::string modeRefusal(const std::string& mode, const Provided& provided, const std::string& brdfName);

}  // namespace ibl::brdf
