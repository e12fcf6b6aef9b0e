#include "render/montecarlo/mis_pixel_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/error.hpp"

namespace ibl::render {

namespace {

constexpr std::size_t kCandidates = kMisShareCandidates.size();

// A pixel's pooled values: the finite second moments, a count of pixels that could not reach
// each candidate (+Inf kept out of the sums), the sum of y / q0 and the samples.
using Pooled = WindowSums<2 * kCandidates + 2>;

Pooled::Values pooledValues(const MisProbePixel& px) {
  Pooled::Values v{};
  if (!(px.samples > 0)) return v;
  for (std::size_t j = 0; j < kCandidates; ++j) {
    if (std::isinf(px.secondMoment[j]) || std::isnan(px.secondMoment[j]))
      v[kCandidates + j] = 1;
    else
      v[j] = px.secondMoment[j];
  }
  v[2 * kCandidates] = px.sum;
  v[2 * kCandidates + 1] = px.samples;
  return v;
}

}  // namespace

std::vector<int> admissibleEnvCounts(int samplesPerPass, bool compensatedTable) {
  std::vector<int> counts;
  const int maxEnv = compensatedTable ? samplesPerPass - 1 : samplesPerPass;
  for (const double c : kMisShareCandidates) {
    const int k = std::clamp(static_cast<int>(std::lround(c * samplesPerPass)), 0, maxEnv);
    if (std::find(counts.begin(), counts.end(), k) == counts.end()) counts.push_back(k);
  }
  return counts;  // ascending, as the candidates are
}

double interpolateSecondMoment(const std::array<double, kCandidates>& m, double c) {
  for (std::size_t j = 0; j + 1 < kCandidates; ++j) {
    const double c0 = kMisShareCandidates[j], c1 = kMisShareCandidates[j + 1];
    if (c > c1) continue;
    if (c == c0) return m[j];
    if (c == c1) return m[j + 1];
    if (std::isinf(m[j]) || std::isinf(m[j + 1])) return std::numeric_limits<double>::infinity();
    const double t = (c - c0) / (c1 - c0);
    return m[j] + t * (m[j + 1] - m[j]);
  }
  return m[kCandidates - 1];
}

MisPixelAllocation allocateMisPerPixel(const MisProbeImage& probe, int samplesPerPass, bool compensatedTable,
                                       const MisSampleCost& cost, int poolRadius) {
  const int n = samplesPerPass;
  const std::vector<int> counts = admissibleEnvCounts(n, compensatedTable);
  const std::size_t kc = counts.size();
  // The default split's count (F = 1/2), for pixels the probe saw nothing at and for the baseline.
  RenderSettings half;
  half.samples = n;
  const int defaultK = misEnvSamples(half, compensatedTable);
  std::vector<double> costOf(kc);
  for (std::size_t k = 0; k < kc; ++k) costOf[k] = cost.at(static_cast<double>(counts[k]) / n);

  // Per object pixel the relative variance per sample of each count (Inf: it cannot reach a sample).
  const Pooled pooled(probe.width, probe.height, [&](int x, int y) {
    return pooledValues(probe.pixels[static_cast<std::size_t>(y) * probe.width + x]);
  });
  struct Pixel {
    std::size_t index;
    std::vector<double> v;
  };
  std::vector<Pixel> informed, edge;
  std::size_t objectPixels = 0;
  std::vector<std::size_t> uninformed;
  MisPixelAllocation a;
  a.width = probe.width;
  a.height = probe.height;
  a.samplesPerPass = n;
  a.envSamples.assign(probe.pixels.size(), defaultK);
  for (int y = 0; y < probe.height; ++y)
    for (int x = 0; x < probe.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * probe.width + x;
      // A background pixel next to the object gets its neighbours' allocation too: at half the
      // render's size (mis_probe) it stands for render pixels on the silhouette.
      const Pooled::Values w = pooled.window(x, y, poolRadius);
      const double samples = w[2 * kCandidates + 1];
      if (!(samples > 0)) continue;
      const double mean = w[2 * kCandidates] / samples;
      std::array<double, kCandidates> m{};
      for (std::size_t j = 0; j < kCandidates; ++j)
        m[j] = w[kCandidates + j] > 0.5 ? std::numeric_limits<double>::infinity() : w[j] / samples;
      objectPixels += probe.pixels[i].samples > 0;
      Pixel p{i, std::vector<double>(kc)};
      bool anyFinite = false;
      for (std::size_t k = 0; k < kc; ++k) {
        const double mk = interpolateSecondMoment(m, static_cast<double>(counts[k]) / n);
        p.v[k] = std::isinf(mk) ? mk : std::max(mk - mean * mean, 0.0) / (mean * mean + 0.01);
        anyFinite |= std::isfinite(p.v[k]);
      }
      // Nothing seen (a dark window) or nothing finite: every split is as good as far as the probe
      // knows; such a pixel takes the image's most common count (below), out of the efficiency.
      if (!(mean > 0) || !anyFinite) {
        uninformed.push_back(i);
        continue;
      }
      // The efficiency counts the object's pixels; the background's ride along with their choice.
      if (!(probe.pixels[i].samples > 0)) {
        edge.push_back(std::move(p));
        continue;
      }
      informed.push_back(std::move(p));
    }

  // (sum v) x (sum cost) of a choice per informed pixel.
  const auto product = [&](const std::vector<std::size_t>& choice) {
    double r = 0, t = 0;
    for (std::size_t p = 0; p < informed.size(); ++p) {
      r += informed[p].v[choice[p]];
      t += costOf[choice[p]];
    }
    return r * t;
  };
  // The default count is a candidate's (lround(N / 2) = ceil(N / 2), capped as misEnvSamples caps).
  const std::size_t defaultIndex =
      static_cast<std::size_t>(std::find(counts.begin(), counts.end(), defaultK) - counts.begin());
  if (defaultIndex >= kc) throw ToolError("", "mis per-pixel allocation: the default count is not a candidate");
  std::vector<std::size_t> best(informed.size(), defaultIndex);
  const double baseline = product(best);
  double bestProduct = baseline;
  double bestLambda = 0;  // 0: a fixed count won
  std::vector<std::size_t> choice(informed.size());
  const auto consider = [&](double lambda) {
    const double value = product(choice);
    if (value < bestProduct) {
      bestProduct = value;
      best = choice;
      bestLambda = lambda;
    }
  };
  // Image-wide fixed counts.
  for (std::size_t k = 0; k < kc; ++k) {
    std::fill(choice.begin(), choice.end(), k);
    consider(0);
  }
  // Per-pixel argmin of v + lambda cost over a log grid of lambda about the baseline's ratio.
  double r0 = 0;
  for (const Pixel& p : informed) r0 += std::isfinite(p.v[defaultIndex]) ? p.v[defaultIndex] : 0;
  const double lambda0 = informed.empty() ? 1 : std::max(r0, 1e-30) / (informed.size() * cost.at(0.5));
  for (int g = -12; g <= 12; ++g) {
    const double lambda = lambda0 * std::exp2(g);
    for (std::size_t p = 0; p < informed.size(); ++p) {
      double bestValue = std::numeric_limits<double>::infinity();
      std::size_t bestK = best[p];
      for (std::size_t k = 0; k < kc; ++k) {
        const double value = informed[p].v[k] + lambda * costOf[k];
        if (value < bestValue) {
          bestValue = value;
          bestK = k;
        }
      }
      choice[p] = bestK;
    }
    consider(lambda);
  }

  for (std::size_t p = 0; p < informed.size(); ++p) a.envSamples[informed[p].index] = counts[best[p]];
  std::map<int, std::size_t> chosen;
  for (const Pixel& p : informed) ++chosen[a.envSamples[p.index]];
  int common = defaultK;
  std::size_t most = 0;
  for (const auto& [k, count] : chosen)
    if (count > most) {
      most = count;
      common = k;
    }
  for (const std::size_t i : uninformed) a.envSamples[i] = common;

  std::map<int, std::size_t> histogram;
  double envShare = 0;
  // Background pixels by the winning rule: the same lambda's argmin, or the winning fixed count.
  for (const Pixel& p : edge) {
    std::size_t k = informed.empty() ? defaultIndex : best[0];
    if (bestLambda > 0) {
      double bestValue = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < kc; ++j)
        if (const double value = p.v[j] + bestLambda * costOf[j]; value < bestValue) {
          bestValue = value;
          k = j;
        }
    }
    a.envSamples[p.index] = counts[k];
  }
  for (std::size_t i = 0; i < probe.pixels.size(); ++i) {
    if (!(probe.pixels[i].samples > 0)) continue;
    ++histogram[a.envSamples[i]];
    envShare += static_cast<double>(a.envSamples[i]) / n;
  }
  a.meanEnvShare = objectPixels > 0 ? envShare / static_cast<double>(objectPixels) : 0.5;
  a.estimatedGain = std::isfinite(baseline) && bestProduct > 0 ? baseline / bestProduct : 1;
  for (const auto& [k, count] : histogram) {
    if (!a.histogram.empty()) a.histogram += ' ';
    a.histogram += std::to_string(k) + ':' + std::to_string(count);
  }
  return a;
}

std::string MisPixelAllocation::report() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "per-pixel mean F %.4g, estimated gain %.3g over F 1/2; n_env:pixels ", meanEnvShare,
                estimatedGain);
  return buf + histogram;
}

}  // namespace ibl::render
