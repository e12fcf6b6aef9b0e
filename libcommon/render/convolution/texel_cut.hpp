#pragma once
// A mixed-level cut of the cube's texel quadtree for --level auto: each
// texel of the cut is one texel of some level (in place of its four children
// at the next finer one), evaluated at its power centroid. The cut is grown
// from the region level, whose texels are about as wide as the BRDF's lobe,
// by splitting, greatest first, the texel of largest relative spread
//   s = (P - |m|^2 / P) / P_region
// (P: its power, luminance x solid angle; m: the sum of its level-0 texels'
// centre directions times their power; P - |m|^2 / P is P times the
// power-weighted mean squared distance of those directions from their mean,
// to which the second-order error of evaluating the texel at its power
// centroid is proportional: the first-order one cancels there). P_region is
// the power of the texel's ancestor at the region level, plus a floor
// radiance times its solid angle: a pixel's lobe sees about that much light,
// so s is the texel's share of a pixel's relative error, with relMSE's floor
// (a pixel below sqrt(0.01) counts as that) in radiance. Dim regions above the
// floor are cut as finely as bright ones where the lobe is narrow, those below
// it by their absolute error, and a lobe as wide as the sphere (region: the
// coarsest level) refines where the light is. A weight per direction scales s
// where the pixels that reflect toward it see a narrower lobe (the squared
// ratio of widths: the error is second order in texel size over lobe width),
// so the grazing views' squeezed lobes at the object's rim get finer texels. The probe of --level auto measures each
// cut against level 0 (docs/brdf-render.md).
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "envmap/cube.hpp"
#include "render/convolution/power_centroids.hpp"

namespace ibl::render {

struct CutTexel {
  int level, face, i, j;
  bool operator==(const CutTexel&) const = default;
};

class TexelCuts {
 public:
  // levels[l]: the cube's level l (face size F / 2^l), centroids[l] its power centroids (same
  // length); regionLevel: see above, the coarsest a cut uses (clamped to the levels there are);
  // floorRadiance: see above (luminance); weight: of a map-space unit direction (a texel's power
  // centroid), see above.
  TexelCuts(const std::vector<CubeMap>& levels, const std::vector<PowerCentroids>& centroids, int regionLevel,
            double floorRadiance, const std::function<double(const glm::dvec3&)>& weight);

  int regionLevel() const { return static_cast<int>(faceSizes_.size()) - 1; }
  // The summed relative spread of every texel of one level up to the region's (the uniform cut there).
  double uniformSpread(int level) const;
  // The cut of fewest splits whose summed relative spread is at most `budget` (splitting stops at
  // level 0, whose texels have spread 0), in storage order of levels, faces and rows.
  std::vector<CutTexel> cut(double budget) const;
  // A texel's relative spread (levels 0 to the region's).
  double spread(const CutTexel& t) const;

 private:
  std::vector<int> faceSizes_;                // per level, 0 to the region's
  std::vector<std::vector<double>> spreads_;  // per level, (face F + j) F + i
};

}  // namespace ibl::render
