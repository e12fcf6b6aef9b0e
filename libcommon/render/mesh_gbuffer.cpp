#include "render/mesh_gbuffer.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "gl/errors.hpp"
#include "render/render_program.hpp"

namespace ibl::render {

namespace {

constexpr int kFloatsPerVertex = 10;  // position 3, normal 3, tangent 4
const char* const kSamplerNames[3] = {"ibl_uGPosition", "ibl_uGNormal", "ibl_uGTangent"};

gl::ShaderProgram buildGBufferProgram(const RenderSettings& settings) {
  const std::string defines = settings.camera == Camera::Persp ? "#define IBL_CAMERA_PERSP 1\n" : "";
  gl::ShaderSource vertex, fragment;
  vertex.addText("brdf-render (generated)", 1, "#version 410 core\n" + defines);
  vertex.addFile("render/lib/gbuffer.vert");
  fragment.addText("brdf-render (generated)", 1, "#version 410 core\n");
  fragment.addFile("render/lib/gbuffer.frag");
  return gl::ShaderProgram("render/lib/gbuffer.vert + gbuffer.frag",
                           {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}});
}

}  // namespace

MeshGBuffer::MeshGBuffer(const mesh::TriangleMesh& mesh)
    : vao_(gl::VertexArray::create()),
      vertices_(gl::Buffer::create()),
      vertexCount_(static_cast<int>(mesh.positions.size())),
      fbo_(gl::Framebuffer::create()),
      depth_(gl::Renderbuffer::create()) {
  std::vector<float> data;
  data.reserve(mesh.positions.size() * kFloatsPerVertex);
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    const auto &p = mesh.positions[k], &n = mesh.normals[k];
    const auto& t = mesh.tangents[k];
    data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, t.z, t.w});
  }
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  const int sizes[3] = {3, 3, 4}, offsets[3] = {0, 3, 6};
  for (int a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(static_cast<std::size_t>(offsets[a]) * sizeof(float)));
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  for (auto& t : textures_) t = gl::Texture::create();
  gl::checkGlError("uploading the mesh");
}

void MeshGBuffer::rasterise(const RenderSettings& settings) {
  if (settings.width != width_ || settings.height != height_) {
    width_ = settings.width;
    height_ = settings.height;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    GLenum drawBuffers[3];
    for (int k = 0; k < 3; ++k) {
      glBindTexture(GL_TEXTURE_2D, textures_[k].id());
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width_, height_, 0, GL_RGBA, GL_FLOAT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + k, GL_TEXTURE_2D, textures_[k].id(), 0);
      drawBuffers[k] = GL_COLOR_ATTACHMENT0 + k;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    glDrawBuffers(3, drawBuffers);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw ToolError("", "G-buffer framebuffer incomplete (status 0x" + gl::hex(status) + ")");
  }
  const gl::ShaderProgram program = buildGBufferProgram(settings);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
  const float zero[4] = {0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) glClearBufferfv(GL_COLOR, k, zero);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  program.use();
  const double aspect = static_cast<double>(settings.width) / settings.height;
  glUniform2f(program.uniform("ibl_uHalfExtent"), static_cast<float>(kHalfHeight * aspect),
              static_cast<float>(kHalfHeight));
  const double d = cameraDistance(settings);
  glUniform1f(program.uniform("ibl_uCameraDistance"), static_cast<float>(d));
  // The mesh lies within the unit sphere: depth from d - 1 to d + 1, with a margin.
  glUniform2f(program.uniform("ibl_uDepthRange"), static_cast<float>(std::max(d - 1.01, 1e-3 * d)),
              static_cast<float>(d + 1.01));
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, vertexCount_);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkGlError("rasterising the mesh's G-buffer");
}

std::vector<float> MeshGBuffer::read(int texture) const {
  std::vector<float> data(static_cast<std::size_t>(width_) * height_ * 4);
  glBindTexture(GL_TEXTURE_2D, textures_[texture].id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, data.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::checkGlError("reading the mesh's G-buffer");
  return data;
}

void MeshGBuffer::bind(const gl::ShaderProgram& program, int firstUnit) const {
  for (int k = 0; k < 3; ++k) {
    glActiveTexture(GL_TEXTURE0 + firstUnit + k);
    glBindTexture(GL_TEXTURE_2D, textures_[k].id());
    glUniform1i(program.uniform(kSamplerNames[k]), firstUnit + k);
  }
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace ibl::render
