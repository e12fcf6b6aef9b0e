#version 410 core
// One triangle covering the viewport, made from gl_VertexID (no vertex buffer):
// vertices (-1,-1), (3,-1), (-1,3). Pairs with ibl::gl::FullscreenTriangle.
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
  gl_Position = vec4(p, 0.0, 1.0);
}
