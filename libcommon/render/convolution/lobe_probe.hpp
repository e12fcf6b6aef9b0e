#pragma once
// How wide a BRDF's lobe is and how far it reaches, for the convolution's
// --convolution-definition auto: a short GPU probe draws stratified samples
// from the BRDF's own sampleBRDF at N = +Z and the views of kProbeViewDegrees,
// each (but 0 degrees) along both tangent axes (azimuth 0, toward +X, and 90,
// toward +Y: an anisotropic lobe is narrowest along one of them), and
// estimates with g = Y(f_r) N.L, per view, the BRDF's floor f_min (the smallest f_r the
// samples see) and, of g's fast component g' = g - f_min N.L (what varies; the floor is a
// lambert term, which one evaluation per texel integrates as it does lambert),
// the effective solid angle
// Omega = (int g)^2 / int g^2 (a cap of solid angle S gives S; lambert gives
// 3 pi / 2), the lobe's narrow width (sqrt(Omega) sqrt(b / a), a >= b the
// axes of the g^2-weighted spread about its peak: a grazing view squeezes the
// lobe against the horizon), and the angle from the mirror direction within
// which all but kLobeMassLeftOut of int g lies; per view, the narrower width
// and the larger radius of the two azimuths.
#include <array>
#include <cstddef>
#include <memory>

#include "brdf/compiled_brdf.hpp"

namespace ibl::gl {
class ShaderProgram;
class FloatRenderTarget;
}  // namespace ibl::gl
namespace ibl::brdf {
struct UploadedBrdfTextures;
}  // namespace ibl::brdf

namespace ibl::render {

// Views of the probe, degrees from N. The first kProbeViews begin the bands of view angles;
// band b lies between views b and b + 1 and takes the larger definition of the two, so the last
// band, [89.5, 90], closes at the horizon view kHorizonViewDegrees (cos^2 89.5 = 7.6e-5 of a
// sphere's pixels lie there, but every pixel of a grazing plane may). The grazing views are
// dense: the lobe narrows fastest there (GGX alpha 0.01: narrow width 0.0053, 0.0022, 0.0013,
// 0.00097 rad at 85, 88, 89, 89.5 degrees; docs/convolution.md for the horizon's limit).
inline constexpr std::size_t kProbeViews = 6;  // the bands
inline constexpr std::size_t kBandViews = kProbeViews + 1;
inline constexpr double kHorizonViewDegrees = 89.99;
inline constexpr std::array<double, kBandViews> kProbeViewDegrees = {
    0.0, 45.0, 75.0, 85.0, 88.0, 89.5, kHorizonViewDegrees};

// Share of int g (at each probe view) allowed outside the lobe radius.
inline constexpr double kLobeMassLeftOut = 1e-3;
// The least share of int g a floor must carry (floor x pi against int g) to be taken out.
inline constexpr double kFloorShare = 1e-2;

struct LobeWidth {
  double effectiveSolidAngle = 0;                // sr, narrowest of the views up to 75 degrees (reported)
  double width = 0;                              // sqrt(effectiveSolidAngle): an angular width in radians
  std::array<double, kBandViews> narrowWidth{};  // radians, per view of kProbeViewDegrees
  // Radians from the mirror direction holding all but kLobeMassLeftOut of int g, per view
  // and (radius) at every view; >= pi: the lobe is not gathered about the mirror direction.
  std::array<double, kBandViews> radiusByView{};
  // The BRDF's floor per view: the smallest luminance of f_r the samples see (N.L >= 0.2), where
  // it carries at least kFloorShare of int g (f_r >= floor: a lambert term), else 0.
  std::array<double, kBandViews> floorByView{};
  // The directional albedo per view, int g (luminance; the larger of the two azimuths).
  std::array<double, kBandViews> albedoByView{};
  double radius = 4;
};

// The probe, measured lazily: upTo(d) measures the views the bands reaching a view angle of d
// degrees need (those up to d and the next), each view once (at most twice, see upTo); the rest keep narrowWidth 2 pi
// and radiusByView 0. A rough lobe whose --level auto settles on a coarser level (K = 1 there)
// never pays for the grazing views of the full-size image. Needs a current GL context.
class LobeProbe {
 public:
  explicit LobeProbe(const brdf::CompiledBrdf& brdf);
  ~LobeProbe();
  // faceSize > 0: a view is first measured at 64^2 samples and only re-measured at the full 256^2
  // where K at that face size might exceed 1 (K = 1 even at half the coarse narrow width: the
  // view's radius and floor, unused at K = 1, stay coarse); faceSize 0: every view at 256^2.
  const LobeWidth& upTo(double maxViewDegrees, int faceSize = 0);
  // The views those bands need, each measured at 64^2 at least (the cuts of --level auto weigh
  // texels by the widths; K is upTo's).
  const LobeWidth& coarseUpTo(double maxViewDegrees);

 private:
  void measure(std::size_t view, int grid);
  const LobeWidth& summarise();  // the figures over the views measured
  const brdf::CompiledBrdf& brdf_;
  LobeWidth lobe_;
  std::array<int, kBandViews> grid_{};  // samples per side each view was measured at; 0: not yet
  std::array<double, kBandViews> solidAngle_{};
  std::unique_ptr<gl::ShaderProgram> program_;
  std::unique_ptr<gl::FloatRenderTarget> target_, coarseTarget_;
  std::unique_ptr<brdf::UploadedBrdfTextures> textures_;
};

// Every view (upTo(90)). Needs a current GL context.
LobeWidth measureLobeWidth(const brdf::CompiledBrdf& brdf);

// Sub-cells per texel side so that a sub-cell is at most 1/kCellsPerLobe of
// a lobe's width w: K = max(1, ceil(kCellsPerLobe (2 / F) / w)), 2/F the
// angular width of the largest texel (at a face's centre) of face size F.
inline constexpr double kCellsPerLobe = 4;
int cellsForWidth(double width, int faceSize, double cellsPerLobe = kCellsPerLobe);

// The horizon's rule: where a view's mirror direction lies within a quarter of its lobe's narrow
// width of the horizon (90 degrees - theta_v < w / 4), the horizon's kink (N.L and the shadowing
// reach 0) cuts the lobe's cells, and a quarter width leaves up to 5.4% (GGX alpha 0.3 at
// 89.9 degrees); that view takes kHorizonCellsPerLobe cells per width (docs/convolution.md).
inline constexpr double kHorizonCellsPerLobe = 8;
double cellsPerLobe(double viewDegrees, double width);
// cellsForWidth at view v's narrow width and cellsPerLobe.
int viewCells(const LobeWidth& lobe, std::size_t view, int faceSize);

}  // namespace ibl::render
