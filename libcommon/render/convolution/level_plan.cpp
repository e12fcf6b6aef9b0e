#include "render/convolution/level_plan.hpp"

#include <algorithm>
#include <cmath>

#include "metrics/image_metrics.hpp"
#include "render/convolution/convolution_texels.hpp"
#include "render/render_program.hpp"

namespace ibl::render {

int cutRegionLevel(int faceSize, double lobeWidth, int probeSize) {
  if (probeSize > kMaxLevelProbeSize) return 0;
  int region = 0;
  while (region < coarsestLevel(faceSize) && M_PI / 2 / (faceSize >> (region + 1)) <= lobeWidth) ++region;
  return region;
}

int levelProbeSize(int width, int height, Camera camera, double lobeWidth) {
  const double halfExtent = kHalfHeight * std::max(1.0, static_cast<double>(width) / height) *
                            (camera == Camera::Persp ? kPerspProbeFactor : 1.0);
  return std::max(kLevelProbeSize,
                  static_cast<int>(std::ceil(kProbeSamplesPerLobe * 4 * halfExtent / lobeWidth - 1e-9)));
}

ImageSize shrunkTo(int width, int height, int longerSide) {
  const double scale = std::min(1.0, static_cast<double>(longerSide) / std::max(width, height));
  return {std::max(1, static_cast<int>(std::lround(width * scale))),
          std::max(1, static_cast<int>(std::lround(height * scale)))};
}

CutWeight::CutWeight(const LobeWidth& widths, const glm::dmat3& envToWorld, double viewSpread)
    : narrowWidth_(widths.narrowWidth), envToWorld_(envToWorld), viewSpread_(viewSpread) {}

double CutWeight::operator()(const glm::dvec3& direction) const {
  const glm::dvec3 world = envToWorld_ * direction;
  const double view = std::min(90.0, (std::acos(std::clamp(world.z, -1.0, 1.0)) + viewSpread_) / 2 * 180 / M_PI);
  std::size_t b = 1;
  while (b + 1 < kProbeViews && kProbeViewDegrees[b] < view) ++b;
  const double t =
      std::clamp((view - kProbeViewDegrees[b - 1]) / (kProbeViewDegrees[b] - kProbeViewDegrees[b - 1]), 0.0, 1.0);
  const double w = (1 - t) * narrowWidth_[b - 1] + t * narrowWidth_[b];
  return std::max(1.0, std::pow(narrowWidth_[0] / w, 2));
}

double cutFloorRadiance(const LobeWidth& widths) {
  double albedo = 0;
  for (std::size_t b = 0; b < kProbeViews; ++b) {
    const double lower = std::cos(kProbeViewDegrees[b] * M_PI / 180);
    const double upper = b + 1 < kProbeViews ? std::cos(kProbeViewDegrees[b + 1] * M_PI / 180) : 0.0;
    albedo += (lower * lower - upper * upper) * widths.albedoByView[b];
  }
  return albedo > 0 ? std::sqrt(kRelMseEpsilon) / albedo : 0;
}

int searchCutLevel(int regionLevel, const std::function<bool(int)>& within) {
  const int top = 2 * regionLevel;
  const int start = std::clamp(2 * (regionLevel - 2), 2, top);
  int kept = 0;
  const auto probe = [&](int n) {
    if (!within(n)) return false;
    kept = n;
    return true;
  };
  int good = 0, bad = 0;  // the coarsest cut within (0: level 0 itself) and the finest over
  if (probe(start)) {
    good = start;
    while (good + 2 <= top && probe(good + 2)) good += 2;
    bad = good + 2;  // past the region level: never probed
  } else {
    bad = start;
    while (bad - 2 >= 2 && !probe(bad - 2)) bad -= 2;
    good = bad - 2 >= 2 ? bad - 2 : 0;
  }
  if (good >= 2 && bad <= top) probe(good + 1);
  return kept;
}

}  // namespace ibl::render
