#include "render/montecarlo/mis_allocation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace ibl::render {

const std::vector<double>& misProbeFractions() {
  static const std::vector<double> f{1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 3.0 / 4, 7.0 / 8, 15.0 / 16};
  return f;
}

RenderSettings misProbeSettings(const RenderSettings& settings) {
  RenderSettings p = settings;
  const int longSide = std::max(settings.width, settings.height);
  const double scale = std::min(1.0, 64.0 / longSide);
  p.width = std::max(1, static_cast<int>(std::lround(settings.width * scale)));
  p.height = std::max(1, static_cast<int>(std::lround(settings.height * scale)));
  p.samples = 32;
  p.passes = 1;
  p.misSampling = MisSampling::TwoSample;
  p.misAllocation = MisAllocation::Fixed;
  p.seed = settings.seed ^ 0x6d697370u;  // "misp": not the render's own random numbers
  return p;
}

double misProbeRelativeVariance(const Accumulation& a) {
  const Resolved r = resolve(a, Background::Black);
  double sum = 0;
  std::uint64_t terms = 0;
  for (int y = 0; y < r.colour.height; ++y)
    for (int x = 0; x < r.colour.width; ++x) {
      if (a.sum.at(x, y, 3) <= 0) continue;  // background
      for (int c = 0; c < 3; ++c) {
        const double m = r.colour.at(x, y, c);
        sum += r.variance.at(x, y, c) / (m * m + 0.01);
        ++terms;
      }
    }
  return terms > 0 ? sum / static_cast<double>(terms) : 0.0;
}

std::string MisChoice::report() const {
  std::string s;
  for (std::size_t k = 0; k < relativeVariance.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%.4g:%.4g", k ? " " : "", misProbeFractions()[k], relativeVariance[k]);
    s += buf;
  }
  return s;
}

MisChoice chooseMisEnvFraction(const std::vector<double>& relativeVariance, const MisSampleCost& cost) {
  const auto& f = misProbeFractions();
  if (relativeVariance.size() != f.size())
    throw ToolError("", "mis probe: " + std::to_string(relativeVariance.size()) + " variances for " +
                            std::to_string(f.size()) + " fractions");
  MisChoice c;
  c.relativeVariance = relativeVariance;
  double best = INFINITY;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double v = relativeVariance[k] * cost.at(f[k]);
    if (!std::isfinite(v)) continue;  // a probe image with NaN/Inf variance never wins
    if (v < best || (v == best && std::abs(f[k] - 0.5) < std::abs(c.fraction - 0.5))) {
      best = v;
      c.fraction = f[k];
    }
  }
  return c;
}

}  // namespace ibl::render
