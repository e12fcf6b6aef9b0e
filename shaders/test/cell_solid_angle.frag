#version 410 core
// One sub-cell per pixel: pixel (x, y) of a (6 F K) x (F K) target is sub-cell (x mod FK, y) of
// face x / FK, placed as shaders/render/convolution.frag places it (the texel's lower corner and
// width in float, as libcommon/render/convolution_texels stores them; centre a0 + (u + 1/2) h).
#include "render/lib/cell_solid_angle.glsl"
uniform int uFaceSize;
uniform int uCells;
out vec4 fragColour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int side = uFaceSize * uCells;
  int x = p.x % side, y = p.y;
  int i = x / uCells, j = y / uCells, u = x % uCells, v = y % uCells;
  float width = 2.0 / float(uFaceSize);
  float a0 = -1.0 + width * float(i), b0 = -1.0 + width * float(j);
  float h = width / float(uCells);
  float a = a0 + (float(u) + 0.5) * h, b = b0 + (float(v) + 0.5) * h;
  fragColour = vec4(ibl_cellSolidAngle(a, b, h), a, b, h);
}
