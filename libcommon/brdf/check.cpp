#include "brdf/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include "brdf/chi_square.hpp"
#include "brdf/pdf_integral.hpp"
#include "core/error.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"

namespace ibl::brdf {

namespace {

constexpr int kQuantileCells = 16;  // rings, and sectors per ring, from the pilot's quantiles
constexpr int kMaxBins = 4096;
constexpr double kPi = 3.14159265358979323846;
constexpr int kSecondInitialSplit = 7;  // the pdf integral's second node set (its first: 8x8)

struct ParameterSet {
  std::string label;
  std::vector<Parameter> values;
};

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// The defaults (with overrides), then each float at min and max and each bool flipped.
std::vector<ParameterSet> parameterSets(const std::vector<Parameter>& params) {
  std::vector<ParameterSet> sets{{"defaults", params}};
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Parameter& p = params[i];
    std::vector<float> ends;
    if (p.type == ParamType::Float) ends = {p.min, p.max};
    if (p.type == ParamType::Bool) ends = {p.value[0] != 0 ? 0.0f : 1.0f};
    for (float v : ends) {
      if (p.type == ParamType::Float && v == p.value[0]) continue;
      ParameterSet s{p.name + "=" + number(v), params};
      s.values[i].value[0] = v;
      sets.push_back(std::move(s));
    }
  }
  return sets;
}

struct Frame {
  float n[3] = {0, 0, 1}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
  double v[3] = {0, 0, 1};
};

struct Pass {
  const gl::ShaderProgram& program;
  gl::FloatRenderTarget target;
};

void setCommon(const gl::ShaderProgram& p, const Frame& f, int width, std::uint32_t seed) {
  glUniform3fv(p.uniform("ibl_uN"), 1, f.n);
  glUniform3fv(p.uniform("ibl_uX"), 1, f.x);
  glUniform3fv(p.uniform("ibl_uY"), 1, f.y);
  const FloatDirection v = unitFloatDirection(f.v[0], f.v[1], f.v[2]);
  glUniform3f(p.uniform("ibl_uV"), v[0], v[1], v[2]);
  glUniform1i(p.uniform("ibl_uWidth"), width);
  glUniform1ui(p.uniform("ibl_uSeed"), seed);
}

std::vector<float> draw(const Pass& pass, const gl::FullscreenTriangle& tri) {
  pass.target.bind();
  tri.draw();
  return pass.target.readRgba();
}

bool bad(float v) {
  return !std::isfinite(v) || v < 0;
}

struct Angles {
  double theta, phi;
};
// Angles around N (frame X, Y, N = the axes) of a direction, in double.
Angles anglesOf(double x, double y, double z) {
  return {std::atan2(std::sqrt(x * x + y * y), z), std::atan2(y, x)};
}

// Edges at quantiles of the values over [lo, hi]: `cells` equal-probability
// cells, plus tail quantiles (1/64 and 1/256 from each end, where there are
// enough values), so mass piled against an end (a lobe at the horizon) gets
// narrow cells too. Uniform edges when there are too few values.
std::vector<double> quantileEdges(std::vector<double> v, int cells, double lo, double hi) {
  std::vector<double> e{lo, hi};
  if (v.size() >= static_cast<std::size_t>(cells) * 8) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))]; };
    for (int k = 1; k < cells; ++k) e.push_back(at(double(k) / cells));
    for (double tail : {1.0 / 64, 1.0 / 256})
      if (tail * v.size() >= 8) e.push_back(at(tail)), e.push_back(at(1 - tail));
  } else {
    for (int k = 1; k < cells; ++k) e.push_back(lo + (hi - lo) * k / cells);
  }
  std::sort(e.begin(), e.end());
  return e;
}

// Splits cells much wider than a neighbour geometrically, so that no cell is more
// than kMaxRatio times wider than the next: a lobe's tail, next to a narrow
// quantile cell, then meets cells no wider than its distance to the lobe, and
// the midpoint sub-cells resolve it. Zero-width cells are dropped first.
// A narrow cluster of pilot values inside a much wider cell (a lobe squeezed
// in phi at grazing angles, holding less mass than one quantile cell) gets
// edges of its own, so the refinement below resolves it.
std::vector<double> clusterEdges(std::vector<double> edges, std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t cells = edges.size() - 1;
  for (std::size_t i = 0; i < cells; ++i) {
    const auto lo = std::lower_bound(values.begin(), values.end(), edges[i]);
    const auto hi = std::lower_bound(values.begin(), values.end(), edges[i + 1]);
    const std::size_t n = static_cast<std::size_t>(hi - lo);
    if (n < 8) continue;
    const double a = *(lo + n / 20), b = *(lo + n - 1 - n / 20), w = edges[i + 1] - edges[i];
    if (b - a < 0.25 * w) {
      const double pad = 0.5 * (b - a) + 1e-6;
      edges.push_back(std::max(edges[i], a - pad));
      edges.push_back(std::min(edges[i + 1], b + pad));
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

// The float32 step of a value: what a pdf computed from a direction's
// components in float can tell apart.
double floatStep(double c) {
  const float f = std::abs(static_cast<float>(c));
  return double(std::nextafter(f, 2.0f * f + 1.0f)) - double(f);
}

// The smallest angle a float32 direction at theta resolves, along theta and
// along phi: a component's step over its rate of change, the coarser of the
// two components (a pdf may use either; GGX at grazing uses l + v, whose x and y
// cancel). Derivatives are floored at 1e-3, so the step stays finite at the
// horizon and the pole.
double thetaResolution(double theta) {
  const double s = std::sin(theta), c = std::cos(theta);
  return std::max(floatStep(s) / std::max(std::abs(c), 1e-3), floatStep(c) / std::max(s, 1e-3));
}
double phiResolution(double theta) {
  const double s = std::sin(theta);
  return floatStep(s) / std::max(s, 1e-3);
}

// Bins narrower than these many float32 steps of L hold too few distinct
// directions: the sampler's and the quadrature's roundings then decide counts.
constexpr double kThetaResolutionCells = 4;
// Along phi the sampler's own rounding (L through the frame and normalize) moves
// directions by about a step too; so do the quadrature's, differently: 32 steps.
constexpr double kPhiResolutionCells = 32;
// How far (in float32 steps of L along phi) rounding moves a sample across a bin edge.
constexpr double kEdgeSteps = 1;

// Edges closer than minWidth(x) to the previous one are dropped; `keep` (the
// horizon) always stays, its too-close neighbour going instead.
std::vector<double> dropNarrowCells(std::vector<double> e, const std::function<double(double)>& minWidth,
                                    std::optional<double> keep) {
  std::sort(e.begin(), e.end());
  std::vector<double> u{e.front()};
  for (double x : e) {
    const bool kept = keep && x == *keep;
    if (kept && u.size() > 1 && x < u.back() + minWidth(u.back())) u.pop_back();
    if (kept || x > u.back() + std::max(1e-12, minWidth(u.back()))) u.push_back(x);
  }
  if (u.back() < e.back()) {
    if (u.size() > 2 && e.back() < u.back() + minWidth(u.back()) && !(keep && u.back() == *keep)) u.pop_back();
    if (u.back() < e.back()) u.push_back(e.back());
  }
  return u;
}

// cyclic: the first and last cells are neighbours (phi wraps around).
std::vector<double> refineEdges(std::vector<double> e, bool cyclic, double kMaxRatio,
                                const std::function<double(double)>& minWidth, std::optional<double> keep = {}) {
  std::vector<double> u = dropNarrowCells(std::move(e), minWidth, keep);
  for (bool changed = true; changed && u.size() < 400;) {
    changed = false;
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
      const double w = u[i + 1] - u[i];
      const double first = u[1] - u[0], last = u[u.size() - 1] - u[u.size() - 2];
      const double left = i > 0 ? u[i] - u[i - 1] : (cyclic ? last : w);
      const double right = i + 2 < u.size() ? u[i + 2] - u[i + 1] : (cyclic ? first : w);
      // The cut leaves a remainder no narrower than the neighbour (else it is cut
      // in half): a sliver of a few float32 steps would undo dropNarrowCells.
      if (w > kMaxRatio * left * 1.0001) {
        u.insert(u.begin() + i + 1, w - kMaxRatio * left >= left ? u[i] + kMaxRatio * left : u[i] + 0.5 * w);
        changed = true;
      } else if (w > kMaxRatio * right * 1.0001) {
        u.insert(u.begin() + i + 1, w - kMaxRatio * right >= right ? u[i + 1] - kMaxRatio * right : u[i] + 0.5 * w);
        changed = true;
      }
    }
  }
  return u;
}

int findCell(const std::vector<double>& edges, double x) {
  const auto it = std::upper_bound(edges.begin() + 1, edges.end() - 1, x);
  return static_cast<int>(it - edges.begin()) - 1;
}

}  // namespace

bool CheckReport::passed() const {
  return std::none_of(cases.begin(), cases.end(), [](const CaseResult& c) { return c.failed(); });
}

int CheckReport::warnings() const {
  return static_cast<int>(
      std::count_if(cases.begin(), cases.end(), [](const CaseResult& c) { return c.warnAlbedo || c.warnReciprocity; }));
}

CheckReport runCheck(const CompiledBrdf& brdf, const CheckOptions& o) {
  if (!brdf.provided.hasPdf())
    throw ToolError("", brdf.displayName + ":" + std::to_string(brdf.provided.sampleLine) +
                            ": --check needs pdfBRDF next to sampleBRDF");
  const gl::ShaderProgram evalProgram = buildProgram(brdf.displayName, brdf.library, "brdf/check/eval.frag");
  const gl::ShaderProgram sampleProgram = buildProgram(brdf.displayName, brdf.library, "brdf/check/sample.frag");
  const Pass eval{evalProgram, gl::FloatRenderTarget(o.evalSide, o.evalSide)};
  const Pass sample{sampleProgram, gl::FloatRenderTarget(o.sampleWidth, o.sampleHeight)};
  const Pass pilot{sampleProgram, gl::FloatRenderTarget(o.pilotSide, o.pilotSide)};
  const gl::ShaderProgram integrateProgram = buildProgram(brdf.displayName, brdf.library, "brdf/check/integrate.frag");
  const gl::FullscreenTriangle tri;
  glDisable(GL_BLEND);
  const UploadedBrdfTextures textures = uploadBrdfTextures(brdf.uploadTextures);  // measured tables

  const auto sets = parameterSets(brdf.parameters);
  CheckReport report;
  report.brdf = brdf.displayName;
  const int tests = static_cast<int>(sets.size() * o.viewAngles.size());
  report.pThreshold = sidakLevel(o.familyLevel, tests);
  // One case; `seed` picks the pilot, the samples and the random directions.
  auto runCase = [&](const ParameterSet& set, double angle, std::uint32_t seed) {
    CaseResult r;
    r.set = set.label;
    r.viewAngle = angle;
    Frame f;
    const double t = angle * kPi / 180;
    f.v[0] = std::sin(t) * std::cos(o.viewPhi), f.v[1] = std::sin(t) * std::sin(o.viewPhi), f.v[2] = std::cos(t);

    // 1. Values and reciprocity at random L.
    eval.program.use();
    setParameterUniforms(eval.program, set.values);
    setCommon(eval.program, f, o.evalSide, seed);
    textures.bind(eval.program);
    const auto ev = draw(eval, tri);
    for (std::size_t i = 0; i < ev.size(); i += 4) {
      if (bad(ev[i]) || bad(ev[i + 1]) || bad(ev[i + 2]))
        ++r.badValues;
      else if (std::isfinite(ev[i + 3]))
        r.reciprocity = std::max(r.reciprocity, double(ev[i + 3]));
    }

    // Pilot samples (another seed) place the bin edges.
    pilot.program.use();
    setParameterUniforms(pilot.program, set.values);
    setCommon(pilot.program, f, o.pilotSide, seed + 1);
    textures.bind(pilot.program);
    glUniform1i(pilot.program.uniform("ibl_uStage"), 0);
    const auto pv = draw(pilot, tri);
    std::vector<Angles> pilotAngles;
    std::vector<float> pilotPdfs;
    std::vector<double> thetas;
    for (std::size_t i = 0; i < pv.size(); i += 4) {
      if (!(pv[i + 3] > 0) || !std::isfinite(pv[i + 3])) continue;
      pilotAngles.push_back(anglesOf(pv[i], pv[i + 1], pv[i + 2]));
      pilotPdfs.push_back(pv[i + 3]);
      thetas.push_back(pilotAngles.back().theta);
    }
    // Neighbouring bins differ in width by at most `ratio`; a coarser ratio when that makes too many.
    std::vector<double> thetaEdges;
    std::vector<std::vector<double>> phiEdges;
    std::vector<int> ringStart;
    int rings = 0;
    // The pilot's phi values inside one ring (its own, not borrowed).
    auto ringPhis = [&](int ring) {
      std::vector<double> v;
      for (const Angles& a : pilotAngles)
        if (findCell(thetaEdges, a.theta) == ring) v.push_back(a.phi);
      return v;
    };
    for (double ratio : {3.0, 5.0, 8.0, 16.0}) {
      thetaEdges = quantileEdges(thetas, kQuantileCells, 0, kPi);
      thetaEdges.push_back(kPi / 2);  // the horizon is always an edge: the pdf usually stops there
      thetaEdges = refineEdges(
          thetaEdges, false, ratio, [](double t) { return kThetaResolutionCells * thetaResolution(t); }, kPi / 2);
      rings = static_cast<int>(thetaEdges.size()) - 1;
      phiEdges.assign(rings, {});
      ringStart.assign(rings + 1, 0);
      for (int ring = 0; ring < rings; ++ring) {
        std::vector<double> phis;
        for (const Angles& a : pilotAngles)
          if (findCell(thetaEdges, a.theta) == ring) phis.push_back(a.phi);
        // A ring with too few pilot samples for its own quantiles (a lobe's edge)
        // borrows those of the nearest rings, widening until there are enough.
        for (int grow = 1; phis.size() < static_cast<std::size_t>(kQuantileCells) * 8 && grow <= rings; ++grow) {
          const double lo = thetaEdges[std::max(0, ring - grow)], hi = thetaEdges[std::min(rings, ring + 1 + grow)];
          phis.clear();
          for (const Angles& a : pilotAngles)
            if (a.theta >= lo && a.theta < hi) phis.push_back(a.phi);
        }
        const double phiStep =
            kPhiResolutionCells * std::max(phiResolution(thetaEdges[ring]), phiResolution(thetaEdges[ring + 1]));
        phiEdges[ring] = refineEdges(clusterEdges(quantileEdges(phis, kQuantileCells, -kPi, kPi), ringPhis(ring)), true,
                                     ratio, [&](double) { return phiStep; });
        ringStart[ring + 1] = ringStart[ring] + static_cast<int>(phiEdges[ring].size()) - 1;
      }
      if (ringStart[rings] <= kMaxBins) break;
    }
    const int bins = ringStart[rings];
    if (bins > kMaxBins)
      throw ToolError("", brdf.displayName + ": --check: too many bins (" + std::to_string(bins) + ")");
    // 2. Expected counts: the integral of pdfBRDF over each bin, adaptive
    // (brdf/pdf_integral.hpp), each point binned by its float32 direction as the samples are.
    std::vector<SphereRect> rects;
    std::vector<float> cells;  // (theta0, theta1, phi0, phi1) per bin, for debugging output
    for (int ring = 0; ring < rings; ++ring)
      for (std::size_t sec = 0; sec + 1 < phiEdges[ring].size(); ++sec) {
        rects.push_back({thetaEdges[ring], thetaEdges[ring + 1], phiEdges[ring][sec], phiEdges[ring][sec + 1]});
        for (double v : {thetaEdges[ring], thetaEdges[ring + 1], phiEdges[ring][sec], phiEdges[ring][sec + 1]})
          cells.push_back(static_cast<float>(v));
      }
    auto binOfAngles = [&](const Angles& a) {
      const int ring = findCell(thetaEdges, a.theta);
      return ringStart[ring] + findCell(phiEdges[ring], a.phi);
    };
    const PdfEvaluator evaluatePdf = [&](const std::vector<FloatDirection>& dirs) {
      const int width = 512, height = static_cast<int>((dirs.size() + width - 1) / width);
      std::vector<float> texels(static_cast<std::size_t>(width) * height * 4, 0.0f);
      for (std::size_t k = 0; k < dirs.size(); ++k)
        for (int c = 0; c < 3; ++c) texels[4 * k + c] = dirs[k][c], texels[4 * k + 3] = 1.0f;
      const gl::Texture directionTexture = gl::createFloatTexture2D(width, height, 4, texels.data());
      const Pass integrate{integrateProgram, gl::FloatRenderTarget(width, height)};
      integrate.program.use();
      setParameterUniforms(integrate.program, set.values);
      setCommon(integrate.program, f, width, seed);
      textures.bind(integrate.program);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, directionTexture.id());
      glUniform1i(integrate.program.uniform("ibl_uDirections"), 0);
      const auto iv = draw(integrate, tri);
      std::vector<float> v(dirs.size());
      for (std::size_t k = 0; k < dirs.size(); ++k) v[k] = iv[4 * k];
      return v;
    };
    const double n = static_cast<double>(o.sampleWidth) * o.sampleHeight;
    PdfIntegralOptions io;
    io.cellTolerance = o.quadratureTolerance / n;
    std::vector<PilotPoint> pilotPoints;
    for (std::size_t k = 0; k < pilotAngles.size(); ++k)
      pilotPoints.push_back({pilotAngles[k].theta, pilotAngles[k].phi, binOfAngles(pilotAngles[k]), pilotPdfs[k]});
    const BinOfDirection binOfDirection = [&](const FloatDirection& d) {
      return binOfAngles(anglesOf(d[0], d[1], d[2]));
    };
    // Twice, on different nodes (8x8 and 7x7 sub-cells to start with): where a
    // lobe is a few float32 steps of L wide, pdfBRDF sees its half vector only to
    // a fraction of alpha, and the two integrals differ by what float32 (and the
    // quadrature) cannot resolve. That spread is each bin's uncertainty in the
    // chi-square; elsewhere both agree to the tolerance and nothing is loosened.
    const PdfIntegral pi = integratePdf(rects, evaluatePdf, binOfDirection, pilotPoints, io);
    PdfIntegralOptions io2 = io;
    io2.initialSplit = kSecondInitialSplit;
    const PdfIntegral pi2 = integratePdf(rects, evaluatePdf, binOfDirection, pilotPoints, io2);
    r.badValues += pi.badValues + pi2.badValues;
    r.quadraturePoints = static_cast<long>(pi.points + pi2.points);
    r.unresolvedCells = pi.unresolvedCells + pi2.unresolvedCells;
    std::vector<double> integral(bins), spread(bins + 1);
    for (int b = 0; b < bins; ++b)
      integral[b] = 0.5 * (pi.perBin[b] + pi2.perBin[b]), spread[b] = std::abs(pi.perBin[b] - pi2.perBin[b]) * n;
    const double total = 0.5 * (pi.total + pi2.total);
    spread[bins] = std::abs(pi.total - pi2.total) * n;
    r.pdfIntegral = std::max(pi.total, pi2.total);

    // The samples, then pdfBRDF and the albedo weight at the same directions.
    sample.program.use();
    setParameterUniforms(sample.program, set.values);
    setCommon(sample.program, f, o.sampleWidth, seed + 2);
    textures.bind(sample.program);
    glUniform1i(sample.program.uniform("ibl_uStage"), 0);
    const auto sv = draw(sample, tri);
    glUniform1i(sample.program.uniform("ibl_uStage"), 1);
    const auto sw = draw(sample, tri);
    std::vector<double> observed(bins + 1, 0.0);  // the last cell: no sample (pdf 0)
    long mismatches = 0;
    double sum[3] = {0, 0, 0}, sumSq[3] = {0, 0, 0};
    for (std::size_t i = 0; i < sv.size(); i += 4) {
      const float pdf = sv[i + 3], pdfEval = sw[i];
      if (!std::isfinite(pdf) || pdf < 0 || bad(pdfEval) || !std::isfinite(sw[i + 1]) || !std::isfinite(sw[i + 2]) ||
          !std::isfinite(sw[i + 3])) {
        ++r.badValues;
        continue;
      }
      if (pdf == 0) {
        observed[bins] += 1;
        continue;
      }
      observed[binOfAngles(anglesOf(sv[i], sv[i + 1], sv[i + 2]))] += 1;
      const double rel = std::abs(double(pdf) - pdfEval) / std::max(double(pdf), double(pdfEval));
      r.maxMismatch = std::max(r.maxMismatch, rel);
      if (rel > o.pdfTolerance) ++mismatches;
      for (int c = 0; c < 3; ++c) sum[c] += sw[i + 1 + c], sumSq[c] += double(sw[i + 1 + c]) * sw[i + 1 + c];
    }
    std::vector<double> expected(bins + 1);
    for (int b = 0; b < bins; ++b) expected[b] = integral[b] * n;
    expected[bins] = std::max(0.0, 1.0 - total) * n;
    // Each bin's uncertainty: the two integrals' spread, and the samples within
    // a float32 step of L of a phi edge, whose side of it rounding decides (the
    // sampler's L and pdfBRDF's L round differently): a bin's count times one
    // step over its width, 3% for the narrowest bins (32 steps), ~1e-5 for
    // ordinary ones. Only where a lobe is a few steps wide does it matter.
    std::vector<double> uncertainty(spread);
    for (int ring = 0; ring < rings; ++ring) {
      const double step = std::max(phiResolution(thetaEdges[ring]), phiResolution(thetaEdges[ring + 1]));
      for (int b = ringStart[ring]; b < ringStart[ring + 1]; ++b) {
        const double width = rects[b].phi1 - rects[b].phi0, edge = expected[b] * kEdgeSteps * step / width;
        uncertainty[b] = std::hypot(spread[b], edge);
      }
    }
    const ChiSquareResult chi = chiSquareTest(observed, expected, uncertainty);
    if (std::getenv("BRDFIBL_CHECK_DEBUG")) {  // the worst bins, to diagnose a failing case
      std::vector<int> idx(bins);
      for (int b = 0; b < bins; ++b) idx[b] = b;
      std::sort(idx.begin(), idx.end(), [&](int a, int b) {
        return std::pow(observed[a] - expected[a], 2) / (expected[a] + 1e-9) >
               std::pow(observed[b] - expected[b], 2) / (expected[b] + 1e-9);
      });
      double po = 0, pe = 0;  // the pooled cells (expecting under 5)
      for (int b = 0; b <= bins; ++b)
        if (expected[b] < 5) po += observed[b], pe += expected[b];
      std::fprintf(stderr, "pooled O %g E %g nosample O %g E %g chi2 %g\n", po, pe, observed[bins], expected[bins],
                   chi.statistic);
      std::sort(idx.begin(), idx.end(), [&](int a, int b) {
        auto c = [&](int x) {
          return expected[x] < 5
                     ? -1.0
                     : std::pow(observed[x] - expected[x], 2) / (expected[x] + uncertainty[x] * uncertainty[x]);
        };
        return c(a) > c(b);
      });
      for (int k = 0; k < 8 && k < bins; ++k) {
        const int b = idx[k];
        std::fprintf(stderr, "%s %.1f bin %d th [%.9g %.9g] ph [%.9g %.9g] O %g E %g U %g\n", set.label.c_str(), angle,
                     b, cells[4 * b], cells[4 * b + 1], cells[4 * b + 2], cells[4 * b + 3], observed[b], expected[b],
                     uncertainty[b]);
      }
    }
    r.chiSquare = chi.statistic, r.dof = chi.degreesOfFreedom, r.pValue = chi.pValue;
    r.mismatchShare = mismatches / n;
    for (int c = 0; c < 3; ++c) {
      const double mean = sum[c] / n, var = std::max(0.0, sumSq[c] / n - mean * mean);
      if (mean >= r.albedo) r.albedo = mean, r.albedoError = std::sqrt(var / n);
    }
    r.failValues = r.badValues > 0;
    r.failChiSquare = !(r.pValue >= report.pThreshold);
    r.failIntegral = !(r.pdfIntegral <= 1 + o.integralTolerance);
    r.failMismatch = r.mismatchShare > o.mismatchFraction;
    r.warnAlbedo = r.albedo - 3 * r.albedoError > 1 + 1e-3;
    r.warnReciprocity = r.reciprocity > o.reciprocityTolerance;
    return r;
  };
  std::uint32_t caseIndex = 0;
  for (const ParameterSet& set : sets) {
    for (double angle : o.viewAngles) {
      ++caseIndex;
      CaseResult r = runCase(set, angle, o.seed * 7919u + caseIndex * 4u);
      if (r.failChiSquare) {
        // A chi-square failure must repeat with independent samples and bins: the
        // false-failure rate per case is then threshold^2, while a wrong sampler
        // (p ~ 0) still fails. Other failures are deterministic and not retried.
        CaseResult again = runCase(set, angle, o.seed * 7919u + caseIndex * 4u + 0x8000000u);
        if (!again.failChiSquare) {
          r.chiSquare = again.chiSquare, r.dof = again.dof, r.pValue = again.pValue;
          r.failChiSquare = false;
        }
        r.retried = true;
      }
      report.cases.push_back(r);
    }
  }
  return report;
}

void printCheckTable(std::ostream& out, const CheckReport& report) {
  out << report.brdf << ": --check, chi-square p threshold " << std::setprecision(3) << report.pThreshold << "\n";
  out << std::left << std::setw(28) << "parameter set" << std::right << std::setw(7) << "bad" << std::setw(11)
      << "min p" << std::setw(10) << "max int" << std::setw(11) << "pdf diff" << std::setw(9) << "albedo"
      << std::setw(10) << "recip"
      << "  verdict\n";
  std::vector<std::string> order;
  for (const CaseResult& c : report.cases)
    if (std::find(order.begin(), order.end(), c.set) == order.end()) order.push_back(c.set);
  for (const std::string& set : order) {
    long bad = 0;
    double minP = 1, maxInt = 0, diff = 0, albedo = 0, recip = 0;
    std::string failures, worstAngle;
    bool warn = false;
    for (const CaseResult& c : report.cases) {
      if (c.set != set) continue;
      bad += c.badValues;
      if (c.pValue < minP) minP = c.pValue;
      maxInt = std::max(maxInt, c.pdfIntegral), diff = std::max(diff, c.mismatchShare);
      albedo = std::max(albedo, c.albedo), recip = std::max(recip, c.reciprocity);
      warn = warn || c.warnAlbedo || c.warnReciprocity;
      const std::string at = "@" + number(c.viewAngle);
      if (c.failValues) failures += " values" + at;
      if (c.failChiSquare) failures += " chi2" + at;
      if (c.failIntegral) failures += " integral" + at;
      if (c.failMismatch) failures += " pdf" + at;
    }
    out << std::left << std::setw(28) << set.substr(0, 27) << std::right << std::setw(7) << bad << std::setw(11)
        << std::setprecision(3) << minP << std::setw(10) << std::setprecision(4) << maxInt << std::setw(11)
        << std::setprecision(3) << diff << std::setw(9) << std::setprecision(4) << albedo << std::setw(10)
        << std::setprecision(3) << recip << "  "
        << (failures.empty() ? (warn ? "pass (warning)" : "pass") : "FAIL:" + failures) << "\n";
  }
  out << (report.passed() ? "PASS" : "FAIL") << " (" << report.cases.size() << " cases, " << report.warnings()
      << " with warnings)\n";
}

std::string checkJson(const CheckReport& report) {
  std::ostringstream s;
  s << std::setprecision(9);
  s << "{\"passed\": " << (report.passed() ? "true" : "false") << ", \"p_threshold\": " << report.pThreshold
    << ", \"cases\": [";
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    const CaseResult& c = report.cases[i];
    s << (i ? ", " : "") << "{\"set\": \"" << c.set << "\", \"view_angle\": " << c.viewAngle
      << ", \"bad_values\": " << c.badValues << ", \"chi_square\": " << c.chiSquare << ", \"dof\": " << c.dof
      << ", \"p_value\": " << c.pValue << ", \"pdf_integral\": " << c.pdfIntegral
      << ", \"pdf_mismatch_share\": " << c.mismatchShare << ", \"pdf_max_mismatch\": " << c.maxMismatch
      << ", \"albedo\": " << c.albedo << ", \"reciprocity\": " << c.reciprocity
      << ", \"chi_square_retried\": " << (c.retried ? "true" : "false")
      << ", \"failed\": " << (c.failed() ? "true" : "false")
      << ", \"warnings\": " << ((c.warnAlbedo || c.warnReciprocity) ? "true" : "false") << "}";
  }
  s << "]}";
  return s.str();
}

}  // namespace ibl::brdf
