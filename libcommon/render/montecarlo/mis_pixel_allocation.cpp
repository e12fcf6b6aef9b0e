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

// A pixel's pooled values: the finite relative variances per candidate, a count of pixels that
// could not reach each candidate (+Inf kept out of the sums), the relative second moments, the
// pixels' means and the object pixels.
constexpr std::size_t kUnreachable = kCandidates, kMoment = 2 * kCandidates, kMean = 3 * kCandidates,
                      kPixels = 3 * kCandidates + 1;
using Pooled = WindowSums<3 * kCandidates + 2>;
// The share of a window's second moment M(c) / (I^2 + 0.01) counted as variance it could not
// resolve: where the probe sees no variance left at several shares (a near-delta lobe sampled
// exactly, its variance below the halves' noise), the least M(c), not the cheapest share, wins;
// an M(c) that grows as 1 / (1 - c) is what the share's unseen variance would grow by.
constexpr double kUnresolvedShare = 1e-3;

// Per probe pixel, the largest relative variance and second moment of any pixel in its window, per
// candidate (at least 0). A window's pooled values leave that pixel out: one probe pixel's single
// sample, a sun in a near-delta lobe's tail, would otherwise set the split of every window it
// falls in (a 9 x 9 block of probe pixels) on an estimate no other pixel there confirms.
using Largest = std::array<double, 2 * kCandidates>;

std::pmr::vector<Largest> windowLargest(const std::pmr::vector<Pooled::Values>& values, int width, int height, int r,
                                        std::pmr::memory_resource* memory) {
  std::pmr::vector<Largest> own(values.size(), Largest{}, memory);
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < kCandidates; ++j) {
      own[i][j] = std::max(0.0, values[i][j]);
      own[i][kCandidates + j] = std::max(0.0, values[i][kMoment + j]);
    }
  const auto grow = [](Largest& into, const Largest& l) {
    for (std::size_t k = 0; k < into.size(); ++k) into[k] = std::max(into[k], l[k]);
  };
  // Separable: the largest over each row's [x - r, x + r], then over the rows [y - r, y + r].
  std::pmr::vector<Largest> rows(values.size(), Largest{}, memory), out(values.size(), Largest{}, memory);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Largest& l = rows[static_cast<std::size_t>(y) * width + x];
      for (int u = std::max(0, x - r); u <= std::min(width - 1, x + r); ++u)
        grow(l, own[static_cast<std::size_t>(y) * width + u]);
    }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Largest& l = out[static_cast<std::size_t>(y) * width + x];
      for (int v = std::max(0, y - r); v <= std::min(height - 1, y + r); ++v)
        grow(l, rows[static_cast<std::size_t>(v) * width + x]);
    }
  return out;
}

// A probe pixel's two-sample variance per sample at each candidate share over I^2 + 0.01:
// M - (c mu_env^2 + (1 - c) mu_brdf^2), each square the product of the two halves' estimates (the
// halves are independent, so the product is unbiased where the square of one mean is not; one
// pixel's value may then be negative, a window's sum rarely is). At c = 0 or 1 one technique
// draws every sample: M - I^2.
Pooled::Values pooledValues(const MisProbePixel& px) {
  Pooled::Values v{};
  if (!(px.samples > 0)) return v;
  const double half = px.samples / 2;
  const std::array<double, 2> mean{px.sum[0] / half, px.sum[1] / half};
  const double pixelMean = (mean[0] + mean[1]) / 2;
  const double scale = pixelMean * pixelMean + 0.01;
  for (std::size_t j = 0; j < kCandidates; ++j) {
    const double m = px.secondMoment[j] / px.samples;
    if (std::isinf(m) || std::isnan(m)) {
      v[kUnreachable + j] = 1;
      continue;
    }
    const double c = kMisShareCandidates[j];
    double squares = mean[0] * mean[1];
    if (c > 0 && c < 1) {
      const double env0 = px.envMean[0][j] / half, env1 = px.envMean[1][j] / half;
      const double brdf0 = (mean[0] - c * env0) / (1 - c), brdf1 = (mean[1] - c * env1) / (1 - c);
      squares = c * env0 * env1 + (1 - c) * brdf0 * brdf1;
    }
    // Below 1e-9 of M the difference is rounding: no variance left.
    const double var = m - squares;
    v[j] = std::isfinite(var) && std::abs(var) > 1e-9 * m ? var / scale : 0.0;
    v[kMoment + j] = m / scale;
  }
  v[kMean] = std::isfinite(pixelMean) ? pixelMean : 0;
  v[kPixels] = 1;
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
                                       const MisSampleCost& cost, int poolRadius, std::pmr::memory_resource* memory) {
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
  std::pmr::vector<Pooled::Values> pixelValues(probe.pixels.size(), memory);
  for (std::size_t i = 0; i < probe.pixels.size(); ++i) pixelValues[i] = pooledValues(probe.pixels[i]);
  const Pooled pooled(
      probe.width, probe.height,
      [&](int x, int y) { return pixelValues[static_cast<std::size_t>(y) * probe.width + x]; }, memory);
  const std::pmr::vector<Largest> largest = windowLargest(pixelValues, probe.width, probe.height, poolRadius, memory);
  // Pixels' probe indices and their kc values each, in one block per kind.
  struct Pixels {
    std::pmr::vector<std::size_t> index;
    std::pmr::vector<double> values;
    explicit Pixels(std::pmr::memory_resource* m) : index(m), values(m) {}
    std::size_t size() const { return index.size(); }
    bool empty() const { return index.empty(); }
  };
  const std::size_t pixelCount = probe.pixels.size();
  Pixels informed(memory), edge(memory);
  informed.index.reserve(pixelCount);
  informed.values.reserve(pixelCount * kc);
  std::pmr::vector<std::size_t> uninformed(memory);
  std::pmr::vector<double> v(kc, memory);
  MisPixelAllocation a;
  a.samplesPerPass = n;
  a.envSamples.assign(probe.pixels.size(), defaultK);
  for (int y = 0; y < probe.height; ++y)
    for (int x = 0; x < probe.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * probe.width + x;
      // A background pixel next to the object gets its neighbours' allocation too: at half the
      // render's size (mis_probe) it stands for render pixels on the silhouette.
      const Pooled::Values w = pooled.window(x, y, poolRadius);
      const double pixels = w[kPixels];
      if (!(pixels > 0)) continue;
      const double mean = w[kMean] / pixels;
      // The window's pixels less the one of largest value per candidate (windowLargest), where
      // any other is left.
      const Largest& top = largest[i];
      const bool trim = pixels > 1.5;
      const double kept = trim ? pixels - 1 : pixels;
      std::array<double, kCandidates> relVar{};
      for (std::size_t j = 0; j < kCandidates; ++j) {
        const double var = w[j] - (trim ? top[j] : 0), moment = w[kMoment + j] - (trim ? top[kCandidates + j] : 0);
        relVar[j] = w[kUnreachable + j] > 0.5
                        ? std::numeric_limits<double>::infinity()
                        : std::max(0.0, var / kept) + kUnresolvedShare * std::max(0.0, moment) / kept;
      }
      bool anyFinite = false;
      for (std::size_t k = 0; k < kc; ++k) {
        v[k] = interpolateAtShare(relVar, static_cast<double>(counts[k]) / n);
        anyFinite |= std::isfinite(v[k]);
      }
      // Nothing seen (a dark window) or nothing finite: every split is as good as far as the probe
      // knows; such a pixel takes the image's most common count (below), out of the efficiency.
      if (!(mean > 0) || !anyFinite) {
        uninformed.push_back(i);
        continue;
      }
      // The efficiency counts the object's pixels; the background's ride along with their choice.
      Pixels& kind = probe.pixels[i].samples > 0 ? informed : edge;
      kind.index.push_back(i);
      kind.values.insert(kind.values.end(), v.begin(), v.end());
    }
  const auto valueOf = [&](const Pixels& p, std::size_t at, std::size_t k) { return p.values[at * kc + k]; };

  // (sum v) x (sum cost) of a choice per informed pixel, and the cost alone (equal products,
  // as where no choice leaves any variance: the cheaper wins).
  struct Score {
    double product, cost;
    bool operator<(const Score& o) const { return product < o.product || (product == o.product && cost < o.cost); }
  };
  const auto product = [&](const std::pmr::vector<std::size_t>& choice) {
    double r = 0, t = 0;
    for (std::size_t p = 0; p < informed.size(); ++p) {
      r += valueOf(informed, p, choice[p]);
      t += costOf[choice[p]];
    }
    return Score{r * t, t};
  };
  // The default count is a candidate's (lround(N / 2) = ceil(N / 2), capped as misEnvSamples caps).
  const std::size_t defaultIndex =
      static_cast<std::size_t>(std::find(counts.begin(), counts.end(), defaultK) - counts.begin());
  if (defaultIndex >= kc) throw ToolError("", "mis per-pixel allocation: the default count is not a candidate");
  std::pmr::vector<std::size_t> best(informed.size(), defaultIndex, memory);
  const Score baseline = product(best);
  Score bestProduct = baseline;
  double bestLambda = 0;  // 0: a fixed count won
  std::pmr::vector<std::size_t> choice(informed.size(), memory);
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
  const auto argmin = [&](const Pixels& p, std::size_t at, double lambda, std::size_t fallback) {
    double bestValue = std::numeric_limits<double>::infinity();
    std::size_t bestK = fallback;
    for (std::size_t k = 0; k < kc; ++k)
      if (const double value = valueOf(p, at, k) + lambda * costOf[k]; value < bestValue) {
        bestValue = value;
        bestK = k;
      }
    return bestK;
  };
  // Every pixel at one end, rendered by that technique's own program (mis.cpp's singleTechnique)
  // at that program's cost.
  const auto singleProgram = [&](std::size_t k, double perSample) {
    double r = 0;
    for (std::size_t p = 0; p < informed.size(); ++p) r += valueOf(informed, p, k);
    const double t = perSample * static_cast<double>(informed.size());
    if (const Score value{r * t, t}; value < bestProduct) {
      bestProduct = value;
      best.assign(informed.size(), k);
      bestLambda = 0;
    }
  };
  if (counts.front() == 0) singleProgram(0, cost.brdfProgram);
  if (counts.back() == n) singleProgram(kc - 1, cost.envProgram);
  // Per-pixel argmin of v + lambda cost over a log grid of lambda about the baseline's ratio.
  double r0 = 0;
  for (std::size_t p = 0; p < informed.size(); ++p)
    if (const double value = valueOf(informed, p, defaultIndex); std::isfinite(value)) r0 += value;
  const double lambda0 = informed.empty() ? 1 : std::max(r0, 1e-30) / (informed.size() * cost.at(0.5));
  for (int g = -12; g <= 12; ++g) {
    const double lambda = lambda0 * std::exp2(g);
    for (std::size_t p = 0; p < informed.size(); ++p) choice[p] = argmin(informed, p, lambda, best[p]);
    consider(lambda);
  }

  for (std::size_t p = 0; p < informed.size(); ++p) a.envSamples[informed.index[p]] = counts[best[p]];
  std::map<int, std::size_t> chosen;
  for (const std::size_t i : informed.index) ++chosen[a.envSamples[i]];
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
  for (std::size_t p = 0; p < edge.size(); ++p) {
    const std::size_t fixed = informed.empty() ? defaultIndex : best[0];
    a.envSamples[edge.index[p]] = counts[bestLambda > 0 ? argmin(edge, p, bestLambda, fixed) : fixed];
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
