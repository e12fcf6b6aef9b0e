#version 410 core
// brdf-render --preview: the tone-mapped image (already sRGB-encoded on the
// CPU by the PNG's own function) into the window, nearest texel, scaled to
// the window. The image's row 0 is its top; the window's y = 0 is its bottom.
uniform sampler2D ibl_uImage;
uniform vec2 ibl_uWindowSize;
out vec4 ibl_outColour;

void main() {
  ivec2 size = textureSize(ibl_uImage, 0);
  vec2 p = vec2(gl_FragCoord.x, ibl_uWindowSize.y - gl_FragCoord.y) / ibl_uWindowSize;
  ivec2 texel = clamp(ivec2(p * vec2(size)), ivec2(0), size - 1);
  ibl_outColour = vec4(texelFetch(ibl_uImage, texel, 0).rgb, 1.0);
}
