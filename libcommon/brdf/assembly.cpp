#include "brdf/assembly.hpp"

#include <algorithm>
#include <filesystem>

#include "brdf/glsl_scan.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"
#include "gl/fullscreen.hpp"

namespace ibl::brdf {

namespace {

constexpr const char* kBrdfSignature = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";

std::string at(const BrdfFile& file, int line) {
  return file.displayName + ":" + std::to_string(line) + ": ";
}

int lineOf(const std::map<std::string, int>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? 0 : it->second;
}

void addFile(Library& library, const std::string& relative) {
  const gl::ShaderSource source(relative);
  library.chunks.insert(library.chunks.end(), source.chunks().begin(), source.chunks().end());
  library.shaderFiles.push_back(relative);
}

std::string glslType(ParamType type) {
  switch (type) {
    case ParamType::Float:
      return "float";
    case ParamType::Bool:
      return "bool";
    case ParamType::Color:
      return "vec3";
  }
  return "float";
}

}  // namespace

Provided analyse(const BrdfFile& file) {
  const auto blocks = file.compiledBlocks();
  if (blocks.empty() || std::none_of(blocks.begin(), blocks.end(), [](auto* b) { return b->kind == "shader"; }))
    throw ToolError("", at(file, 1) + "no ::begin shader block (it must define " + kBrdfSignature + ")");
  const GlobalScan scan = scanGlobals(file);
  Provided p;
  p.brdfLine = lineOf(scan.functions, "BRDF");
  p.sampleLine = lineOf(scan.functions, "sampleBRDF");
  p.pdfLine = lineOf(scan.functions, "pdfBRDF");
  p.piLine = lineOf(scan.names, "PI");
  if (p.brdfLine == 0) {
    const CodeBlock* shader = *std::find_if(blocks.begin(), blocks.end(), [](auto* b) { return b->kind == "shader"; });
    throw ToolError("", at(file, shader->firstLine - 1) + "no BRDF function in the shader block (expected " +
                            kBrdfSignature + " { ... })");
  }
  if (p.pdfLine > 0 && p.sampleLine == 0)
    throw ToolError("", at(file, p.pdfLine) +
                            "pdfBRDF without sampleBRDF: the default cosine sampler has its own pdf; define "
                            "vec3 sampleBRDF(vec2 u, vec3 V, vec3 N, vec3 X, vec3 Y, out float pdf) too");
  for (const Parameter& param : file.parameters)
    if (param.name == "PI" && p.piLine == 0) p.piLine = param.line;  // a uniform named PI defines it too
  return p;
}

Library assembleLibrary(const BrdfFile& file, const Provided& provided) {
  Library library;
  addFile(library, "brdf/prelude.glsl");
  for (const Parameter& p : file.parameters)
    library.chunks.push_back({file.displayName, p.line, "uniform " + glslType(p.type) + " " + p.name + ";\n"});
  if (provided.piLine == 0) addFile(library, "brdf/provide_pi.glsl");
  for (const CodeBlock* block : file.compiledBlocks())
    library.chunks.push_back({file.displayName, block->firstLine, block->text});
  if (!provided.hasSampler()) addFile(library, "brdf/default_sampling.glsl");
  if (provided.hasPdf()) library.chunks.push_back({"brdf-compile (generated)", 1, "#define IBL_BRDF_HAS_PDF 1\n"});
  return library;
}

gl::ShaderSource fragmentSource(const std::vector<gl::SourceChunk>& library, const std::string& mainFile) {
  gl::ShaderSource source;
  for (const gl::SourceChunk& c : library) source.addText(c.displayName, c.firstLine, c.text);
  source.addFile(mainFile);
  return source;
}

gl::ShaderProgram buildProgram(const std::string& brdfName, const std::vector<gl::SourceChunk>& library,
                               const std::string& mainFile) {
  return gl::ShaderProgram(brdfName + " + " + mainFile,
                           {{GL_VERTEX_SHADER, gl::ShaderSource(gl::kFullscreenVertexShader)},
                            {GL_FRAGMENT_SHADER, fragmentSource(library, mainFile)}});
}

void setParameterUniforms(const gl::ShaderProgram& program, const std::vector<Parameter>& parameters) {
  for (const Parameter& p : parameters) {
    const GLint loc = program.uniform(p.name.c_str());
    if (loc < 0) continue;
    if (p.type == ParamType::Float) glUniform1f(loc, p.value[0]);
    if (p.type == ParamType::Bool) glUniform1i(loc, p.value[0] != 0 ? 1 : 0);
    if (p.type == ParamType::Color) glUniform3f(loc, p.value[0], p.value[1], p.value[2]);
  }
}

std::vector<std::string> renderModeFiles() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path dir = dataDir() / "shaders" / "render";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".frag")
      out.push_back("render/" + entry.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string modeRefusal(const std::string& mode, const Provided& provided, const std::string& brdfName) {
  // mis's own other shaders (render/mis_probe.frag) need what mis needs.
  const bool mis = mode == "mis" || mode.rfind("mis_", 0) == 0;
  if (mis && !provided.hasPdf())
    return brdfName + ":" + std::to_string(provided.sampleLine) +
           ": sampleBRDF has no pdfBRDF: the mis mode needs float pdfBRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";
  return "";
}

}  // namespace ibl::brdf
