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
// each candidate (+Inf kept out of the sums), the environment technique's means, the sum of
// y / q0 and the samples.
constexpr std::size_t kMeans = 2 * kCandidates, kSum = 3 * kCandidates, kSamples = 3 * kCandidates + 1;
using Pooled = WindowSums<3 * kCandidates + 2>;

Pooled::Values pooledValues(const MisProbePixel& px) {
  Pooled::Values v{};
  if (!(px.samples > 0)) return v;
  for (std::size_t j = 0; j < kCandidates; ++j) {
    if (std::isinf(px.secondMoment[j]) || std::isnan(px.secondMoment[j]))
      v[kCandidates + j] = 1;
    else
      v[j] = px.secondMoment[j];
  }
  for (std::size_t j = 0; j < kCandidates; ++j) v[kMeans + j] = std::isfinite(px.envMean[j]) ? px.envMean[j] : 0;
  v[kSum] = px.sum;
  v[kSamples] = px.samples;
  return v;
}

// What two-sample's deterministic counts take off the one-sample second moment:
// c mu_env^2 + (1 - c) mu_brdf^2, with mu_brdf = (I - c mu_env) / (1 - c) (the two techniques'
// means add up to I); I^2 at c = 0 or 1, where one technique draws every sample.
double twoSampleSquares(double c, double mean, const std::array<double, kCandidates>& envMean) {
  if (c <= 0 || c >= 1) return mean * mean;
  const double muEnv = interpolateAtShare(envMean, c);
  const double muBrdf = (mean - c * muEnv) / (1 - c);
  return c * muEnv * muEnv + (1 - c) * muBrdf * muBrdf;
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

double interpolateAtShare(const std::array<double, kCandidates>& m, double c) {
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
  std::vector<std::size_t> uninformed;
  MisPixelAllocation a;
  a.samplesPerPass = n;
  a.envSamples.assign(probe.pixels.size(), defaultK);
  for (int y = 0; y < probe.height; ++y)
    for (int x = 0; x < probe.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * probe.width + x;
      // A background pixel next to the object gets its neighbours' allocation too: at half the
      // render's size (mis_probe) it stands for render pixels on the silhouette.
      const Pooled::Values w = pooled.window(x, y, poolRadius);
      const double samples = w[kSamples];
      if (!(samples > 0)) continue;
      const double mean = w[kSum] / samples;
      std::array<double, kCandidates> m{}, envMean{};
      for (std::size_t j = 0; j < kCandidates; ++j) {
        m[j] = w[kCandidates + j] > 0.5 ? std::numeric_limits<double>::infinity() : w[j] / samples;
        envMean[j] = w[kMeans + j] / samples;
      }
      Pixel p{i, std::vector<double>(kc)};
      bool anyFinite = false;
      for (std::size_t k = 0; k < kc; ++k) {
        const double c = static_cast<double>(counts[k]) / n;
        const double mk = interpolateAtShare(m, c);
        // Below 1e-9 of M the difference is rounding: no variance left.
        const double var = mk - twoSampleSquares(c, mean, envMean);
        p.v[k] = std::isinf(mk) ? mk : var > 1e-9 * mk ? var / (mean * mean + 0.01) : 0.0;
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

  // (sum v) x (sum cost) of a choice per informed pixel, and the cost alone (equal products,
  // as where no choice leaves any variance: the cheaper wins).
  struct Score {
    double product, cost;
    bool operator<(const Score& o) const { return product < o.product || (product == o.product && cost < o.cost); }
  };
  const auto product = [&](const std::vector<std::size_t>& choice) {
    double r = 0, t = 0;
    for (std::size_t p = 0; p < informed.size(); ++p) {
      r += informed[p].v[choice[p]];
      t += costOf[choice[p]];
    }
    return Score{r * t, t};
  };
  // The default count is a candidate's (lround(N / 2) = ceil(N / 2), capped as misEnvSamples caps).
  const std::size_t defaultIndex =
      static_cast<std::size_t>(std::find(counts.begin(), counts.end(), defaultK) - counts.begin());
  if (defaultIndex >= kc) throw ToolError("", "mis per-pixel allocation: the default count is not a candidate");
  std::vector<std::size_t> best(informed.size(), defaultIndex);
  const Score baseline = product(best);
  Score bestProduct = baseline;
  double bestLambda = 0;  // 0: a fixed count won
  std::vector<std::size_t> choice(informed.size());
  const auto consider = [&](double lambda) {
    const Score value = product(choice);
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
  // A pixel's count of least v + lambda cost (fallback when every value is +Inf).
  const auto argmin = [&](const Pixel& p, double lambda, std::size_t fallback) {
    double bestValue = std::numeric_limits<double>::infinity();
    std::size_t bestK = fallback;
    for (std::size_t k = 0; k < kc; ++k)
      if (const double value = p.v[k] + lambda * costOf[k]; value < bestValue) {
        bestValue = value;
        bestK = k;
      }
    return bestK;
  };
  // Per-pixel argmin of v + lambda cost over a log grid of lambda about the baseline's ratio.
  double r0 = 0;
  for (const Pixel& p : informed) r0 += std::isfinite(p.v[defaultIndex]) ? p.v[defaultIndex] : 0;
  const double lambda0 = informed.empty() ? 1 : std::max(r0, 1e-30) / (informed.size() * cost.at(0.5));
  for (int g = -12; g <= 12; ++g) {
    const double lambda = lambda0 * std::exp2(g);
    for (std::size_t p = 0; p < informed.size(); ++p) choice[p] = argmin(informed[p], lambda, best[p]);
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
    const std::size_t fixed = informed.empty() ? defaultIndex : best[0];
    a.envSamples[p.index] = counts[bestLambda > 0 ? argmin(p, bestLambda, fixed) : fixed];
  }
  std::size_t objectPixels = 0;
  for (std::size_t i = 0; i < probe.pixels.size(); ++i) {
    if (!(probe.pixels[i].samples > 0)) continue;
    ++objectPixels;
    ++histogram[a.envSamples[i]];
    envShare += static_cast<double>(a.envSamples[i]) / n;
  }
  a.meanEnvShare = objectPixels > 0 ? envShare / static_cast<double>(objectPixels) : 0.5;
  a.estimatedGain = std::isfinite(baseline.product) && bestProduct.product > 0 ? baseline.product / bestProduct.product
                                                                               : baseline.cost / bestProduct.cost;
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
