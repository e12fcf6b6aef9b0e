#pragma once
// How finely the convolution subdivides each texel, and how many texels one
// draw may then sum under the loop limit. A pixel whose view makes angle
// theta_v with its normal has a definition K(theta_v) (per band of
// kProbeViewDegrees: grazing views squeeze the lobe); a texel gets K x K
// sub-cells where its bounding cone comes within lobeRadius of the pixel's
// mirror direction (everywhere when lobeRadius >= pi, as for an explicit
// --convolution-definition K), else one evaluation at its centre
// (docs/brdf-render.md, "Convolution").
#include <array>
#include <cmath>

#include "render/convolution_texels.hpp"
#include "render/lobe_probe.hpp"

namespace ibl::render {

struct ConvolutionDefinition {
  // K per band of views: [0, 45), [45, 75), [75, 85), [85, 88), [88, 89.5), [89.5, 90] degrees
  // (kProbeViewDegrees); a band no pixel of the image reaches keeps 1.
  std::array<int, kProbeViews> cells{1, 1, 1, 1, 1, 1};
  // Radians about the mirror direction where a band's K applies; >= pi: every texel.
  std::array<double, kProbeViews> radii{4, 4, 4, 4, 4, 4};
  double lobeRadius = 4;  // the largest of the bands' radii (reported); >= pi: every texel
  bool capped = false;    // auto wanted more cells than one draw's loop budget allows (kMaxAutoCells)
  bool everywhere() const { return lobeRadius >= M_PI; }
  int largest() const;
  // The views up to 75 degrees (most of a sphere's pixels).
  int bulk() const { return cells[0] > cells[1] ? cells[0] : cells[1]; }
};

// K x K on every texel (an explicit definition).
ConvolutionDefinition uniformDefinition(int k);

// The most cells per side one texel may have in a draw: 1 + (K + 1) + K (K + 1)
// <= the loop budget (32768): 180.
int maxCellsPerSide(long long budget);

// Definition auto: band b takes the larger of cellsForWidth at its two bounding
// views' narrow widths and the larger of their radii (the last band the last
// view's), at most maxCellsPerSide cells (then `capped`: the lobe wants a finer
// cube). Bands that begin beyond maxViewDegrees (the largest angle between a
// visible normal and its view) keep K = 1: no pixel takes them.
ConvolutionDefinition autoDefinition(const LobeWidth& lobe, int faceSize, double maxViewDegrees = 90);

// "0:K 45:K 75:K 85:K 88:K 89.5:K" (metadata).
std::string definitionText(const ConvolutionDefinition& d);

// Pixels one llvmpipe fragment-shader invocation runs in lockstep under one loop counter, at
// most: its 4x4 pixel block (the widest SIMD it compiles, 512 bits, is 16 float lanes).
inline constexpr long long kLanesPerInvocation = 16;

// Texels one draw of `list` may sum: every loop iteration counts against the
// driver's limit (`budget`), the sub-cell loops' included: 1 per texel (the
// texel loop), and for a texel of K > 1 cells per side (K + 1) (rows, with
// the exit test) + K (K + 1) (cells). A pixel of band b subdivides at most
// lobeTexels(list, radii[b]) texels at K_b; the driver counts an invocation's
// kLanesPerInvocation pixels together (a texel costs the most any of them spends
// on it), so a draw of n texels runs at most
// n + min(n c(K_max), kLanesPerInvocation max_b min(n, that) c(K_b)) iterations,
// c(K) = (K + 1) + K (K + 1). ToolError (usage) when one texel alone exceeds the budget.
long long texelsPerDraw(const ConvolutionDefinition& d, const TexelList& list, long long budget);

// Bound over any one pixel (any mirror direction): texels near the lobe lie
// in the cap of radius lobeRadius + 2 alpha_max (alpha_max the largest
// bounding-cone half-angle), so at most its area / the smallest texel solid
// angle of the list (and at most the list).
long long lobeTexels(const TexelList& list, double lobeRadius);

}  // namespace ibl::render
