#pragma once
// How finely the convolution subdivides each texel, and how many texels one
// draw may then sum under the loop limit. A pixel whose view makes angle
// theta_v with its normal has a definition K(theta_v) (per band of
// kProbeViewDegrees: grazing views squeeze the lobe); a texel gets K x K
// sub-cells where its bounding cone comes within lobeRadius of the pixel's
// mirror direction (everywhere when lobeRadius >= pi, as for an explicit
// --convolution-definition K), else one evaluation at its centre. Where the
// BRDF has a flat floor (floors[b] > 0) a texel within the radius is first
// evaluated at T x T points, and only a texel where the BRDF leaves the floor
// at one of them gets K x K. K x K may be split into segments of sub-cell rows,
// each its own draw of the same texels, so K is not bound by one draw's loop
// budget (docs/brdf-render.md, "Convolution").
#include <array>
#include <cmath>

#include "render/convolution/convolution_texels.hpp"
#include "render/convolution/lobe_probe.hpp"

namespace ibl::render {

struct ConvolutionDefinition {
  // K per band of views: [0, 45), [45, 75), [75, 85), [85, 88), [88, 89.5), [89.5, 90] degrees
  // (kProbeViewDegrees); a band no pixel of the image reaches keeps 1.
  std::array<int, kProbeViews> cells{1, 1, 1, 1, 1, 1};
  // Radians about the mirror direction where a band's K applies; >= pi: every texel.
  std::array<double, kProbeViews> radii{4, 4, 4, 4, 4, 4};
  // The BRDF's floor (luminance of f_r) per band, 0: no flat test; and the test's T per side.
  std::array<double, kProbeViews> floors{};
  std::array<int, kProbeViews> testCells{1, 1, 1, 1, 1, 1};
  double lobeRadius = 4;  // the largest of the bands' radii (reported); >= pi: every texel
  bool capped = false;    // auto wanted more cells than maxCellsPerSide allows
  bool everywhere() const { return lobeRadius >= M_PI; }
  int largest() const;
  // The views up to 75 degrees (most of a sphere's pixels).
  int bulk() const { return cells[0] > cells[1] ? cells[0] : cells[1]; }
};

// K x K on every texel (an explicit definition).
ConvolutionDefinition uniformDefinition(int k);

// The most cells per side of a texel of a cube of face size F: a sub-cell's width in face
// coordinates, 2 / (F K), stays at least 2^-17 (64 float ulps of 1, so its centre a0 + (u + 1/2) h
// is placed to 1/128 of it): K <= 2^18 / F (2048 at F = 128, 16384 at F = 16); and one row of
// sub-cells fits a draw's loop budget: 1 + 2 + (K + 1) <= budget.
inline constexpr long long kMaxCellsTimesFace = 1 << 18;
int maxCellsPerSide(int faceSize, long long budget);

// The cosine's rule (docs/convolution-accuracy.md): one evaluation per cell of F K cells per face
// side integrates a lambert furnace to within 0.31 / (F K)^2 of its value at any normal (max over
// 20000 normals; the horizon's kink and the cell centres off the cells' solid-angle centroids),
// so definition auto takes F K >= kCosineCellsPerFace on every texel: at most 1.3e-3 (measured
// worst, stated bound kCosineFurnaceBound). Cubes of 16 faces and more are not affected.
inline constexpr int kCosineCellsPerFace = 16;
inline constexpr double kCosineFurnaceBound = 2e-3;
// ceil(kCosineCellsPerFace / F).
int cosineCells(int faceSize);

// The flat test: a band whose BRDF has a floor (f_r >= floor everywhere, measured by the probe and
// carrying at least kFloorShare of the view's int g) first evaluates a texel near the lobe at
// T x T points, T = ceil(K / kCellsPerLobe) (spacing at most the lobe's narrow width), and keeps
// that T x T sum where every point is within kFloorTolerance of the floor; K x K elsewhere. Only up
// to kMaxTestCells per side (K <= 256); larger K subdivide every texel within the radius.
inline constexpr double kFloorTolerance = 1e-5;
inline constexpr int kMaxTestCells = 64;

// Sub-cell rows per segment: the most rows S (at most the largest K) such that, in every band,
// 1 + (test: (T + 1) + T (T + 1)) + (s + 1) + s (K + 1) <= budget, s = min(S, K).
// ToolError (usage) when not even one row fits.
int segmentRows(const ConvolutionDefinition& d, long long budget);
// Segments a texel range is drawn in: ceil(K_max / S).
int segments(const ConvolutionDefinition& d, long long budget);

// Definition auto: band b takes the larger of viewCells at its two bounding
// views (the horizon's rule included) and the larger of their radii (the last band's upper view
// is the horizon view, kHorizonViewDegrees), at most maxCellsPerSide cells (then `capped`: the lobe wants a finer
// cube), and the smaller of their floors (0 when either has none). Bands that begin beyond maxViewDegrees (the largest
// angle between a visible normal and its view) keep K = 1: no pixel takes them. The cosine's rule
// (cosineCells) then raises every band in use to ceil(16 / F) cells on every texel, F the level-0
// face size finestFaceSize (0: faceSize): a coarser level's texels stand for their level-0 texels
// at their power centroids, which sub-cells would not keep.
ConvolutionDefinition autoDefinition(const LobeWidth& lobe, int faceSize, double maxViewDegrees = 90,
                                     int finestFaceSize = 0);

// "0:K 45:K 75:K 85:K 88:K 89.5:K" (metadata).
std::string definitionText(const ConvolutionDefinition& d);

// Pixels one llvmpipe fragment-shader invocation runs in lockstep under one loop counter, at
// most: its 4x4 pixel block (measured since: an aligned 4x2 block of 8, kLaneBlockWidth/Height in
// convolution_draw_plan; this bound, used where the block plan is not, keeps 16 as a margin).
inline constexpr long long kLanesPerInvocation = 16;

// Texels one draw (one segment) of `list` may sum: every loop iteration counts against the
// driver's limit (`budget`), the sub-cell loops' included: f = farTexelIterations() per texel
// (the texel loop's pass and the exit passes of the loops a texel skips, measured; f more for the
// texel loop's exit), and for a texel of K > 1 cells per side c(K) = the flat test's
// (T + 1) + T (T + 1) (bands with a floor) + (s + 1) (rows of the segment, with
// the exit test) + s (K + 1) (cells), s = min(S, K). A pixel of band b subdivides at most
// lobeTexels(list, radii[b]) texels at K_b; the driver counts an invocation's
// kLanesPerInvocation pixels together (a texel costs the most any of them spends
// on it), so a draw of n texels runs at most
// f (n + 1) + min(n max_b c(K_b), kLanesPerInvocation max_b min(n, that) c(K_b)) iterations.
long long texelsPerDraw(const ConvolutionDefinition& d, const TexelList& list, long long budget);

// Bound over any one pixel (any mirror direction): texels near the lobe lie
// in the cap of radius lobeRadius + 2 alpha_max (alpha_max the largest
// bounding-cone half-angle), so at most its area / the smallest texel solid
// angle of the list (and at most the list).
long long lobeTexels(const TexelList& list, double lobeRadius);

}  // namespace ibl::render
