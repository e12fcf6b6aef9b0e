// Mode convolution: the sum over the cube texels of L_texel f_r max(N.L, 0)
// x solid angle, no randomness (docs/brdf-render.md, "Convolution").
// The texels come from libcommon/render/convolution_texels: only those of
// non-zero radiance above some visible normal's horizon, in visiting order,
// three RGBA32F entries each (world centre + solid angle; radiance + sine of
// the bounding-cone half-angle; face, lower corner a0 b0, width in face
// coordinates). This draw sums texels [ibl_uTexelOffset + ibl_uFirst, + ibl_uCount).
// Sub-cells (libcommon/render/convolution_definition): IBL_CONV_CELLS (generated
// #define) is 1 when some band's definition is above 1; a pixel takes K from ibl_uLobeCells and
// a radius from ibl_uLobeRadii by the band of its view angle (ibl_uBandCos: the
// bands' lower cosines), and a texel whose bounding cone comes within that
// radius of the pixel's mirror direction gets K x K sub-cells, each evaluated at its centre with its own
// exact solid angle (the radiance is the texel's: piecewise constant); any other
// texel, its centre alone. Where the band has a floor (ibl_uLobeFloors > 0: the BRDF's smallest
// f_r, a lambert term), a texel within the radius is first evaluated at T x T points
// (ibl_uTestCells): if f_r stays within IBL_FLOOR_TOLERANCE of the floor at all of them, that
// T x T sum is the texel's, else K x K. K x K may be split in segments of sub-cell rows
// [ibl_uRowBegin, ibl_uRowEnd), one draw each over the same texels; a texel's single
// evaluation or T x T sum is added in the segment that begins at row 0 only.
// IBL_CONV_CURSORS (with IBL_CONV_CELLS; libcommon/render/convolution_draw_plan): each aligned
// IBL_LANE_BLOCK_W x IBL_LANE_BLOCK_H block of pixels (llvmpipe's lanes under one loop counter)
// reads its own range from ibl_uCursors: texel .x from sub-cell row .y up to texel .z row .w
// (rows [0, .w) of texel .z; none when .w = 0), in place of the uniforms' texel and row range.
// Counts (libcommon/render/convolution_renderer reads and clears them; the mode has no
// variance): moments.r the texels given K x K, .g their sub-cells, .b the texels kept at T x T.
// Deterministic: a pixel counts one "sample" (in the one draw with ibl_uMarks = 1),
// so the accumulation's mean is the partial sum and its variance is 0.
#include "render/lib/accumulate.glsl"
#include "render/lib/cell_solid_angle.glsl"
uniform sampler2D ibl_uTexels;
uniform int ibl_uTexelOffset;
uniform int ibl_uTexelCount;    // texels in the list: the loop stops there
uniform int ibl_uMarks;         // 1 in exactly one draw of the run: it counts the pixel
// Per band of views [0, 45), [45, 75), [75, 85), [85, 88), [88, 89.5), [89.5, 90] degrees from N
// (libcommon/render/lobe_probe.hpp, kProbeViewDegrees):
uniform int ibl_uLobeCells[6];     // K
uniform float ibl_uLobeRadii[6];   // radians; >= pi: K x K on every texel
uniform float ibl_uBandCos[5];     // cos 45, 75, 85, 88, 89.5 degrees
uniform float ibl_uLobeFloors[6];  // luminance of f_r; 0: no flat test
uniform int ibl_uTestCells[6];     // T
uniform int ibl_uRowBegin;         // this segment's sub-cell rows
uniform int ibl_uRowEnd;
#if IBL_CONV_CURSORS
uniform isampler2D ibl_uCursors;
#endif

#ifndef IBL_CONV_CELLS
#define IBL_CONV_CELLS 0
#endif
#ifndef IBL_CONV_CURSORS
#define IBL_CONV_CURSORS 0
#endif
// 2^IBL_CONV_ROW_SHIFT texels per row of ibl_uTexels (3 entries each): a constant shift and mask,
// not a per-lane integer division by a uniform, which llvmpipe runs lane by lane (~25% of a lambert).
#ifndef IBL_CONV_ROW_SHIFT
#define IBL_CONV_ROW_SHIFT 11
#endif

vec4 ibl_texelEntry(int k, int e) {
  return texelFetch(ibl_uTexels, ivec2(3 * (k & ((1 << IBL_CONV_ROW_SHIFT) - 1)) + e, k >> IBL_CONV_ROW_SHIFT), 0);
}

#if IBL_CONV_CELLS
// libcommon/render/convolution_definition.hpp, kFloorTolerance.
#define IBL_FLOOR_TOLERANCE 1e-5
// CONVENTIONS' cube table: the (unnormalised) direction of face coordinates (a, b).
vec3 ibl_faceDirection(int face, float a, float b) {
  if (face == 0) return vec3(1.0, -b, -a);
  if (face == 1) return vec3(-1.0, -b, a);
  if (face == 2) return vec3(a, 1.0, b);
  if (face == 3) return vec3(a, -1.0, -b);
  if (face == 4) return vec3(a, -b, 1.0);
  return vec3(-a, -b, -1.0);
}

// The sub-cells' exact solid angles: render/lib/cell_solid_angle.glsl (included above).
#endif

void main() {
  ibl_Shading s;
  if (!ibl_shadingPoint(s)) discard;
  ibl_Accum acc = ibl_accumStart();
#if IBL_CONV_CELLS
  vec3 mirror = reflect(-s.V, s.N);
  float nv = dot(s.N, s.V);
  int band = 0;  // written out, not a loop: no iterations for the driver's loop limit to count
  if (nv <= ibl_uBandCos[0]) band = 1;
  if (nv <= ibl_uBandCos[1]) band = 2;
  if (nv <= ibl_uBandCos[2]) band = 3;
  if (nv <= ibl_uBandCos[3]) band = 4;
  if (nv <= ibl_uBandCos[4]) band = 5;
  int cells = ibl_uLobeCells[band];
  float lobeRadius = ibl_uLobeRadii[band];
  float lobeFloor = ibl_uLobeFloors[band];
  int testCells = ibl_uTestCells[band];
#endif
#if IBL_CONV_CURSORS
  ivec4 cursor = texelFetch(ibl_uCursors, ivec2(gl_FragCoord.xy) / ivec2(IBL_LANE_BLOCK_W, IBL_LANE_BLOCK_H), 0);
  int lastTexel = cursor.w > 0 ? cursor.z : cursor.z - 1;
  for (int k = cursor.x; k <= lastTexel; ++k) {
    int rowBegin = k == cursor.x ? cursor.y : 0;
    int rowEndDraw = k == cursor.z ? cursor.w : 0x7fffffff;
#else
  for (int i = 0; i < ibl_uCount; ++i) {
    int k = ibl_uTexelOffset + ibl_uFirst + i;
#if IBL_CONV_CELLS
    int rowBegin = ibl_uRowBegin, rowEndDraw = ibl_uRowEnd;
#endif
#endif
    if (k >= ibl_uTexelCount) break;
    vec4 e0 = ibl_texelEntry(k, 0);
    float c = dot(s.N, e0.xyz);
#if !IBL_CONV_CELLS
    if (c <= 0.0) continue;  // below this pixel's horizon
    vec3 L = ibl_texelEntry(k, 1).rgb;
    acc.sum += ibl_finite(BRDF(e0.xyz, s.V, s.N, s.X, s.Y) * L * (c * e0.w), acc);
#else
    bool firstSegment = rowBegin == 0;
    vec4 e1 = ibl_texelEntry(k, 1);
    if (c <= -e1.w) continue;  // the whole texel is below this pixel's horizon
    // K x K where it may hold the lobe.
    int n = cells > 1 && acos(clamp(dot(e0.xyz, mirror), -1.0, 1.0)) < lobeRadius + asin(e1.w) ? cells : 1;
    if (n == 1) {
      if (firstSegment && c > 0.0) acc.sum += ibl_finite(BRDF(e0.xyz, s.V, s.N, s.X, s.Y) * e1.rgb * (c * e0.w), acc);
      continue;
    }
    vec4 e2 = ibl_texelEntry(k, 2);
    int face = int(e2.x + 0.5);
    if (lobeFloor > 0.0) {
      // The flat test: T x T points, spaced at most the lobe's narrow width.
      float ht = e2.w / float(testCells);
      vec3 flatSum = vec3(0.0);
      bool onFloor = true;
      for (int v = 0; v < testCells; ++v)
        for (int u = 0; u < testCells; ++u) {
          float a = e2.y + (float(u) + 0.5) * ht, b = e2.z + (float(v) + 0.5) * ht;
          vec3 L = normalize(ibl_uEnvToWorld * ibl_faceDirection(face, a, b));
          float cl = dot(s.N, L);
          if (cl <= 0.0) continue;
          vec3 f = BRDF(L, s.V, s.N, s.X, s.Y);
          onFloor = onFloor && abs(dot(f, vec3(0.2126, 0.7152, 0.0722)) - lobeFloor) <= IBL_FLOOR_TOLERANCE * lobeFloor;
          flatSum += f * (cl * ibl_cellSolidAngle(a, b, ht));
        }
      if (onFloor) {
        if (firstSegment) {
          acc.sum += ibl_finite(flatSum * e1.rgb, acc);
          acc.sumSquares.b += 1.0;
        }
        continue;
      }
    }
    if (firstSegment) acc.sumSquares.rg += vec2(1.0, float(n * n));
    float h = e2.w / float(n);
    int rowEnd = min(n, rowEndDraw);
    for (int v = rowBegin; v < rowEnd; ++v)
      for (int u = 0; u < n; ++u) {
        float a = e2.y + (float(u) + 0.5) * h, b = e2.z + (float(v) + 0.5) * h;
        vec3 L = normalize(ibl_uEnvToWorld * ibl_faceDirection(face, a, b));
        float cl = dot(s.N, L);
        if (cl <= 0.0) continue;
        acc.sum += ibl_finite(BRDF(L, s.V, s.N, s.X, s.Y) * e1.rgb * (cl * ibl_cellSolidAngle(a, b, h)), acc);
      }
#endif
  }
  acc.samples = ibl_uMarks != 0 ? 1.0 : 0.0;
  ibl_writeAccum(acc);
}
