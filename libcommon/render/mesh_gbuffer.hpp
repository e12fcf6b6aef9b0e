#pragma once
#include <vector>
// A mesh on the GPU and its G-buffer: the triangles uploaded once, rasterised
// per render (depth-tested, through the run's camera) into three RGBA32F
// textures, position, normal and tangent (shaders/render/lib/gbuffer.frag),
// that every mode's ibl_shadingPoint reads under IBL_MESH.
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

class MeshGBuffer {
 public:
  explicit MeshGBuffer(const mesh::TriangleMesh& mesh);

  // Rasterises the mesh into textures of the settings' size (reallocated when it changes).
  void rasterise(const RenderSettings& settings);
  // Binds the three textures to units firstUnit.. and sets the program's samplers (program in use).
  void bind(const gl::ShaderProgram& program, int firstUnit) const;
  // The last rasterisation's positions (xyz, covered) and normals (xyz, 0), RGBA per pixel,
  // window row 0 (the bottom) first: what ibl_shadingPoint reads at gl_FragCoord.
  std::vector<float> readPositions() const { return read(0); }
  std::vector<float> readNormals() const { return read(1); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::vector<float> read(int texture) const;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  int vertexCount_ = 0;
  int width_ = 0, height_ = 0;
  gl::Framebuffer fbo_;
  gl::Texture textures_[3];
  gl::Renderbuffer depth_;
};

}  // namespace ibl::render
