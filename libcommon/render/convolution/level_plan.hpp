#pragma once
// The rules of --level auto's plan that need no GL (planConvolution, in
// render/convolution/convolution_renderer, renders the probes): the cuts' region level, the
// probe render's size, the texel cuts' direction weight and floor radiance, and the walk over
// half-step levels that picks the coarsest cut within tolerance (docs/convolution-levels.md).
#include <array>
#include <functional>

#include <glm/glm.hpp>

#include "render/convolution/lobe_probe.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// Size of the --level auto probe render (its longer side, pixels): kProbeSamplesPerLobe pixels'
// mirror directions per lobe width (a narrow lobe's error varies between the pixels of a coarser
// probe), kLevelProbeSize at least; past kMaxLevelProbeSize the render stays at level 0.
inline constexpr int kLevelProbeSize = 8;
inline constexpr double kProbeSamplesPerLobe = 2.4;
inline constexpr double kPerspProbeFactor = 2;  // a perspective camera's probe: this many times the pixels a side
inline constexpr int kMaxLevelProbeSize = 64;
// A cut is kept when its probe relMSE is at most --level-tolerance / kLevelProbeMargin: margin
// for what the probe's pixels do not sample (the image's relMSE measured up to 3.6x the probe's).
inline constexpr double kLevelProbeMargin = 4;
// --level auto's check of the cut it kept: level 0 and the cut rendered at this many times the
// probe's pixels a side (at most the image's size), relMSE in brdfibl:levelCheck; over
// --level-tolerance a warning, or under --strict a failure (render/convolution/level_check).
inline constexpr int kLevelCheckFactor = 2;

// The cuts' region level: the coarsest level, up to coarsestLevel(faceSize), whose texels (about
// pi / 2 / F wide at face size F) are no wider than the lobe's width in radians; 0 when level 1's
// already are, or when the probe (levelProbeSize) would be larger than kMaxLevelProbeSize.
int cutRegionLevel(int faceSize, double lobeWidth, int probeSize);

// The probe's longer side: enough pixels that neighbouring pixels' mirror directions lie at most
// 1 / kProbeSamplesPerLobe of the lobe's width apart (twice their normals' angle, ~2 x 2
// halfExtent / pixels near the object's centre), kLevelProbeSize at least. A perspective
// camera's mirror directions change faster across the image (V turns with the pixel, and the
// visible cap ends where the views are grazing): kPerspProbeFactor times the pixels.
int levelProbeSize(int width, int height, Camera camera, double lobeWidth);

struct ImageSize {
  int width = 0, height = 0;
  bool operator==(const ImageSize&) const = default;
};
// width x height scaled down (never up) so its longer side is about longerSide; each side >= 1.
ImageSize shrunkTo(int width, int height, int longerSide);

// The texel cuts' weight of a map-space direction (TexelCuts): the squared ratio of the lobe's
// narrow width at view 0 to its width at the view of the pixels that reflect toward the
// direction, at least 1. That view is half the direction's angle from +Z in the world (persp:
// plus viewSpread, the camera's angular radius, the largest view taken); the width there by
// linear interpolation between the probe's views.
class CutWeight {
 public:
  CutWeight(const LobeWidth& widths, const glm::dmat3& envToWorld, double viewSpread);
  double operator()(const glm::dvec3& direction) const;

 private:
  std::array<double, kBandViews> narrowWidth_;  // the cut weight reads the first kProbeViews
  glm::dmat3 envToWorld_;
  double viewSpread_;
};

// The radiance below which a region counts as floor: relMSE's sqrt(epsilon) in pixel values over
// the lobe's albedo A, its directional albedo per view averaged over a sphere's image (the share
// of its pixels whose view lies in each band, cos^2 of the band's lower view less the upper's);
// 0 for a lobe of no albedo.
double cutFloorRadiance(const LobeWidth& widths);

// The walk over the half-step levels n / 2 (n = 2 .. 2 regionLevel): within(n) probes the cut of
// level n / 2 and says whether it stays within tolerance. It starts at the region level less 2
// (where rough lobes measured their cut), goes by whole levels toward the answer, then tries the
// half step between the last cut within and the first over; returns the n of the coarsest cut
// found within (the last within(n) that said yes), 0 where level 1 is over.
int searchCutLevel(int regionLevel, const std::function<bool(int)>& within);

}  // namespace ibl::render
