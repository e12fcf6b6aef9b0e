#include "render/convolution/lobe_probe.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include <glm/glm.hpp>

#include "brdf/assembly.hpp"
#include "gl/errors.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"

namespace ibl::render {

namespace {

constexpr int kGrid = 256;       // samples per view: kGrid^2
constexpr int kCoarseGrid = 64;  // samples per view of the first look: kCoarseGrid^2
// A coarse view decides K = 1 alone only if half its narrow width still gives K = 1 (the width's
// estimate from 64^2 stratified samples of a smooth lobe moves by a few percent, not 2x).
constexpr double kCoarseMargin = 2;

struct ViewMeasure {
  double effectiveSolidAngle = 4 * M_PI;
  double narrowWidth = 2 * M_PI;  // 2 sqrt(pi) sqrt(smallest eigenvalue of the spread): a cap's sqrt(area)
  double radius = 4;              // all but kLobeMassLeftOut of int g lies within it of the mirror direction
  double floor = 0;               // the smallest f_r (luminance) of the samples
  double albedo = 0;              // int g: the directional albedo (luminance)
};

// The cosine of the angle at which the weights summed from the largest angle (the smallest
// cosine) down first exceed `mass` (1 when they never do). Only the far tail is sorted: the
// largest-angle 1/64 of the samples (a sampler that follows the lobe puts about 1e-3 of the
// mass in 1e-3 of its samples), and everything only when the tail holds too little; a full
// sort of 256^2 pairs per view was half of the lobe probe's time. Cosines, not angles: acos is
// monotone, so the same sample is found without an acos per sample.
double farQuantileCosine(std::vector<std::pair<double, double>>& cosines, double mass) {
  const auto farther = [](const auto& a, const auto& b) { return a.first < b.first; };
  const auto accumulate = [&](std::size_t n, double& out) {
    double outside = 0;
    for (std::size_t k = 0; k < n; ++k) {
      outside += cosines[k].second;
      if (outside > mass) {
        out = cosines[k].first;
        return true;
      }
    }
    return false;
  };
  const std::size_t tail = std::min(cosines.size(), std::max<std::size_t>(1024, cosines.size() / 64));
  std::nth_element(cosines.begin(), cosines.begin() + static_cast<std::ptrdiff_t>(tail) - (tail > 0), cosines.end(),
                   farther);
  std::sort(cosines.begin(), cosines.begin() + static_cast<std::ptrdiff_t>(tail), farther);
  double cosine = 1;
  if (accumulate(tail, cosine)) return cosine;
  std::sort(cosines.begin(), cosines.end(), farther);
  accumulate(cosines.size(), cosine);
  return cosine;
}

// px: the probe's RGBA (g / pdf, g^2 / pdf, L.x, L.y); view: V.
ViewMeasure measureView(const std::vector<float>& px, const glm::dvec3& view, int grid) {
  ViewMeasure m;
  const auto direction = [&](std::size_t k) {
    const double x = px[k + 2], y = px[k + 3];
    return glm::dvec3(x, y, std::sqrt(std::max(0.0, 1 - x * x - y * y)));
  };
  double g = 0, g2 = 0;
  std::vector<std::size_t> lit;
  lit.reserve(px.size() / 4);
  double floor = HUGE_VAL;  // the smallest f_r = g / N.L the samples see
  for (std::size_t k = 0; k < px.size(); k += 4) {
    if (!(px[k] > 0)) continue;
    g += px[k];
    g2 += px[k + 1];
    lit.push_back(k);
    // Away from the horizon, where L.z rebuilt from float L.x, L.y is accurate.
    const double nl = direction(k).z;
    if (nl >= 0.2) floor = std::min(floor, static_cast<double>(px[k + 1]) / px[k] / nl);
  }
  const double n = static_cast<double>(grid) * grid;
  if (!(g > 0) || !(g2 > 0)) return m;
  m.albedo = g / n;
  m.effectiveSolidAngle = (g / n) * (g / n) / (g2 / n);
  // The fast component g - floor N.L: what is left once the flat floor (a lambert term, exact at one
  // evaluation per texel as lambert is) is taken out; its weights per sample, g' / pdf and g'^2 / pdf.
  if (!std::isfinite(floor) || floor * M_PI < kFloorShare * (g / n)) floor = 0;
  std::vector<std::pair<double, double>> fast;  // (g' / pdf, g'^2 / pdf) per lit sample
  fast.reserve(lit.size());
  double fg = 0, fg2 = 0;
  glm::dvec3 mean(0.0);
  for (std::size_t k : lit) {
    const double w = px[k], gk = px[k + 1] / px[k], share = std::max(0.0, 1 - floor * direction(k).z / gk);
    fast.emplace_back(w * share, w * share * share * gk);
    fg += fast.back().first;
    fg2 += fast.back().second;
    mean += fast.back().second * direction(k);
  }
  m.floor = floor;
  if (!(fg > 0) || !(fg2 > 0)) {  // flat: nothing to resolve
    m.narrowWidth = 2 * M_PI;
    m.radius = 0;
    return m;
  }
  const double fastOmega = (fg / n) * (fg / n) / (fg2 / n);
  // The spread about the g'^2-weighted mean direction (the peak's, as Omega weighs it), in its tangent plane.
  const glm::dvec3 axis = glm::length(mean) > 0 ? glm::normalize(mean) : glm::dvec3(0, 0, 1);
  const glm::dvec3 t1 = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0))
                                                              : glm::cross(axis, glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(axis, t1);
  double s11 = 0, s12 = 0, s22 = 0;
  for (std::size_t i = 0; i < lit.size(); ++i) {
    const glm::dvec3 l = direction(lit[i]);
    const double a = glm::dot(l, t1), b = glm::dot(l, t2), w = fast[i].second / fg2;
    s11 += w * a * a;
    s12 += w * a * b;
    s22 += w * b * b;
  }
  const double half = 0.5 * (s11 + s22), d = std::sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
  // A lobe of axes a >= b has Omega ~ a b: its narrow width is sqrt(Omega) sqrt(b / a), the axes from the spread.
  const double ratio = half + d > 0 ? std::max(0.0, half - d) / (half + d) : 1.0;
  m.narrowWidth = std::sqrt(fastOmega) * std::sqrt(std::sqrt(ratio));
  // The g'-weighted quantile of the angle from the mirror direction, from the far end.
  const glm::dvec3 mirror(-view.x, -view.y, view.z);
  std::vector<std::pair<double, double>> cosines;  // (cosine of the angle, weight)
  cosines.reserve(lit.size());
  for (std::size_t i = 0; i < lit.size(); ++i)
    cosines.emplace_back(std::clamp(glm::dot(direction(lit[i]), mirror), -1.0, 1.0), fast[i].first);
  m.radius = std::acos(farQuantileCosine(cosines, kLobeMassLeftOut * fg));
  return m;
}

}  // namespace

LobeProbe::LobeProbe(const brdf::CompiledBrdf& brdf) : brdf_(brdf) {
  lobe_.effectiveSolidAngle = 4 * M_PI;
  lobe_.radius = 0;
  lobe_.narrowWidth.fill(2 * M_PI);
}

LobeProbe::~LobeProbe() = default;

namespace {

// The views band b needs are b and b + 1; band b is used when its view is within maxViewDegrees.
std::size_t viewsNeeded(double maxViewDegrees) {
  std::size_t needed = 1;
  while (needed < kBandViews && kProbeViewDegrees[needed - 1] <= maxViewDegrees) ++needed;
  return needed;
}

}  // namespace

const LobeWidth& LobeProbe::coarseUpTo(double maxViewDegrees) {
  const std::size_t needed = viewsNeeded(maxViewDegrees);
  for (std::size_t v = 0; v < needed; ++v)
    if (grid_[v] == 0) measure(v, kCoarseGrid);
  return summarise();
}

const LobeWidth& LobeProbe::upTo(double maxViewDegrees, int faceSize) {
  const std::size_t needed = viewsNeeded(maxViewDegrees);
  for (std::size_t v = 0; v < needed; ++v)
    if (grid_[v] == 0) measure(v, faceSize > 0 ? kCoarseGrid : kGrid);
  // A coarse view stays coarse only where K = 1 at this face size, even at half its narrow width,
  // and in both bands it belongs to (b - 1 and b use view b): a band of K > 1 uses its views'
  // radius and floor, which only the full probe measures well.
  const auto wantsCells = [&](std::size_t v) {
    const double w = lobe_.narrowWidth[v];
    return faceSize <= 0 || cellsForWidth(w / kCoarseMargin, faceSize, cellsPerLobe(kProbeViewDegrees[v], w)) > 1;
  };
  for (bool again = true; again;) {
    again = false;
    for (std::size_t v = 0; v < needed; ++v) {
      if (grid_[v] == kGrid) continue;
      const bool neighbourFull = (v > 0 && grid_[v - 1] == kGrid && wantsCells(v - 1)) ||
                                 (v + 1 < needed && grid_[v + 1] == kGrid && wantsCells(v + 1));
      if (wantsCells(v) || neighbourFull) {
        measure(v, kGrid);
        again = true;
      }
    }
  }
  return summarise();
}

const LobeWidth& LobeProbe::summarise() {
  lobe_.effectiveSolidAngle = 4 * M_PI;
  lobe_.radius = 0;
  for (std::size_t v = 0; v < kBandViews; ++v) {
    if (grid_[v] == 0) continue;
    if (kProbeViewDegrees[v] <= 75.0) lobe_.effectiveSolidAngle = std::min(lobe_.effectiveSolidAngle, solidAngle_[v]);
    lobe_.radius = std::max(lobe_.radius, lobe_.radiusByView[v]);
  }
  lobe_.width = std::sqrt(lobe_.effectiveSolidAngle);
  return lobe_;
}

void LobeProbe::measure(std::size_t v, int grid) {
  if (!program_) {
    program_ = std::make_unique<gl::ShaderProgram>(
        brdf::buildProgram(brdf_.displayName, brdf_.library, "render/lib/lobe_probe.frag"));
    textures_ = std::make_unique<brdf::UploadedBrdfTextures>(brdf::uploadBrdfTextures(brdf_.uploadTextures));
  }
  std::unique_ptr<gl::FloatRenderTarget>& target = grid == kGrid ? target_ : coarseTarget_;
  if (!target) target = std::make_unique<gl::FloatRenderTarget>(grid, grid);
  const gl::ShaderProgram& program = *program_;
  program.use();
  brdf::setParameterUniforms(program, brdf_.parameters);
  textures_->bind(program);
  glUniform2i(program.uniform("ibl_uProbeGrid"), grid, grid);
  const double t = kProbeViewDegrees[v] * M_PI / 180;
  lobe_.narrowWidth[v] = 2 * M_PI;
  lobe_.radiusByView[v] = 0;
  lobe_.floorByView[v] = HUGE_VAL;
  lobe_.albedoByView[v] = 0;
  solidAngle_[v] = 4 * M_PI;
  for (const double azimuth : {0.0, M_PI / 2}) {
    if (v == 0 && azimuth > 0) continue;  // the normal view has no azimuth
    const glm::dvec3 view(std::sin(t) * std::cos(azimuth), std::sin(t) * std::sin(azimuth), std::cos(t));
    glUniform3f(program.uniform("ibl_uProbeView"), static_cast<float>(view.x), static_cast<float>(view.y),
                static_cast<float>(view.z));
    target->clear();
    target->bind();
    program.use();
    gl::FullscreenTriangle().draw();
    gl::checkGlError("drawing the lobe probe");
    const ViewMeasure m = measureView(target->readRgba(), view, grid);
    solidAngle_[v] = std::min(solidAngle_[v], m.effectiveSolidAngle);
    lobe_.narrowWidth[v] = std::min(lobe_.narrowWidth[v], m.narrowWidth);
    lobe_.radiusByView[v] = std::max(lobe_.radiusByView[v], m.radius);
    lobe_.floorByView[v] = std::min(lobe_.floorByView[v], m.floor);
    lobe_.albedoByView[v] = std::max(lobe_.albedoByView[v], m.albedo);
  }
  grid_[v] = grid;
}

LobeWidth measureLobeWidth(const brdf::CompiledBrdf& brdf) {
  LobeProbe probe(brdf);
  return probe.upTo(90);
}

int cellsForWidth(double width, int faceSize, double cellsPerLobe) {
  if (!(width > 0)) return 1;
  const double k = std::ceil(cellsPerLobe * (2.0 / faceSize) / width - 1e-9);
  return std::max(1, static_cast<int>(std::min(k, 1e6)));
}

double cellsPerLobe(double viewDegrees, double width) {
  const double elevation = (90 - viewDegrees) * M_PI / 180;  // the mirror direction's, above the horizon
  return elevation < width / 4 ? kHorizonCellsPerLobe : kCellsPerLobe;
}

int viewCells(const LobeWidth& lobe, std::size_t view, int faceSize) {
  const double w = lobe.narrowWidth[view];
  return cellsForWidth(w, faceSize, cellsPerLobe(kProbeViewDegrees[view], w));
}

}  // namespace ibl::render
