// Measured data on the GPU: the GLSL lookup finds the same cells as the CPU
// reference at random directions; a tabulated twin holds the analytic values;
// tabulated sampling passes the same --check (chi-square, pdf consistency) as
// analytic samplers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "brdf/assembly.hpp"
#include "brdf/check.hpp"
#include "brdf/compiled_brdf.hpp"
#include "core/data_paths.hpp"
#include "gl/fullscreen.hpp"
#include "gl/render_target.hpp"
#include "gl/texture_upload.hpp"
#include "gl_test_context.hpp"
#include "measured/measured_brdf.hpp"
#include "measured/merl_lookup.hpp"
#include "measured/merl_table.hpp"
#include "measured/tabulate.hpp"
#include "render/brdf_loading.hpp"

using namespace ibl;
using namespace ibl::measured;
namespace fs = std::filesystem;

namespace {

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("measured_gpu_" + std::to_string(::getpid()) + "_" + name);
}

using Vec = std::array<float, 3>;
float dot(const Vec& a, const Vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// GPU BRDF values of `brdf` at (L[i], V[i]) in the frame (n, x, y).
std::vector<float> gpuValues(const brdf::CompiledBrdf& b, const std::vector<float>& l, const std::vector<float>& v,
                             int side, const Vec& n, const Vec& x, const Vec& y) {
  const gl::ShaderProgram program = brdf::buildProgram(b.displayName, b.library, "test/measured_lookup.frag");
  const gl::Texture lt = gl::createFloatTexture2D(side, side, 4, l.data());
  const gl::Texture vt = gl::createFloatTexture2D(side, side, 4, v.data());
  gl::FloatRenderTarget target(side, side);
  program.use();
  const brdf::UploadedBrdfTextures textures = brdf::uploadBrdfTextures(b.uploadTextures);
  textures.bind(program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, lt.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, vt.id());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.uniform("ibl_uL"), 0);
  glUniform1i(program.uniform("ibl_uV"), 1);
  glUniform3fv(program.uniform("ibl_uN"), 1, n.data());
  glUniform3fv(program.uniform("ibl_uX"), 1, x.data());
  glUniform3fv(program.uniform("ibl_uY"), 1, y.data());
  glDisable(GL_BLEND);
  target.bind();
  gl::FullscreenTriangle().draw();
  return target.readRgba();  // top row first, as the upload: pixel i is direction i
}

}  // namespace

TEST(MeasuredGpu, LookupFindsTheCpuCellAtRandomDirections) {
  test::glContext();
  // Each cell holds its own indices, so the value read names the cell.
  std::vector<float> rgb(kMerlCells * 3);
  for (int i = 0; i < kMerlThetaH; ++i)
    for (int j = 0; j < kMerlThetaD; ++j)
      for (int k = 0; k < kMerlPhiD; ++k) {
        const std::size_t c = merlCell(i, j, k) * 3;
        rgb[c] = float(i), rgb[c + 1] = float(j), rgb[c + 2] = float(k);
      }
  const fs::path p = tempPath("indices.binary");
  writeMerlFile(p.string(), rgb);
  const MerlTable table = readMerlFile(p.string());
  const brdf::CompiledBrdf b = loadMeasuredBrdf(p.string());
  fs::remove(p);

  // A tilted frame, so the lookup's projection onto N, X, Y is exercised too.
  const Vec n = {0.36f, 0.48f, 0.8f}, x = {0.8f, -0.6f, 0.0f};
  const Vec y = {n[1] * x[2] - n[2] * x[1], n[2] * x[0] - n[0] * x[2], n[0] * x[1] - n[1] * x[0]};
  const int side = 256;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> l(side * side * 4, 0.0f), v(side * side * 4, 0.0f);
  for (std::size_t i = 0; i < std::size_t(side) * side; ++i)
    for (auto* w : {&l, &v}) {
      Vec d;
      float len;
      do {
        d = {u(rng), u(rng), u(rng)};
        len = std::sqrt(dot(d, d));
      } while (len > 1 || len < 1e-3f);
      for (int c = 0; c < 3; ++c) (*w)[4 * i + c] = d[c] / len;
    }
  const std::vector<float> g = gpuValues(b, l, v, side, n, x, y);
  int exact = 0, neighbours = 0, belowHorizon = 0, total = side * side;
  for (int r = 0; r < side; ++r)
    for (int col = 0; col < side; ++col) {
      const std::size_t in = std::size_t(r) * side + col, out = in;  // both top row first
      const Vec L = {l[4 * in], l[4 * in + 1], l[4 * in + 2]}, V = {v[4 * in], v[4 * in + 1], v[4 * in + 2]};
      const Vec ll = {dot(L, x), dot(L, y), dot(L, n)}, vl = {dot(V, x), dot(V, y), dot(V, n)};
      const auto cpu = merlLookup(table, ll, vl);
      const float* gpu = &g[4 * out];
      if (!merlCellOf(ll, vl)) ++belowHorizon;
      int off = 0, offBy = 0;
      for (int c = 0; c < 3; ++c) {
        off += gpu[c] != cpu[c];
        offBy = std::max(offBy, int(std::abs(gpu[c] - cpu[c])));
      }
      if (off == 0)
        ++exact;
      else if (off == 1 && offBy == 1)
        ++neighbours;  // a direction on a cell edge, rounded the other way
      else
        ADD_FAILURE() << "cpu cell " << cpu[0] << " " << cpu[1] << " " << cpu[2] << ", gpu " << gpu[0] << " " << gpu[1]
                      << " " << gpu[2];
    }
  EXPECT_GT(belowHorizon, total / 2);  // both halves of the sphere were tried
  EXPECT_LT(belowHorizon, total * 7 / 8);
  // llvmpipe's acos, atan and sqrt differ from libm in the last bits: 0.15% of the
  // directions land in a neighbouring cell; every other one in the same cell.
  EXPECT_GE(exact, total - total / 200) << neighbours << " neighbouring cells";
  EXPECT_EQ(exact + neighbours, total);
}

TEST(MeasuredGpu, TabulatedGgxTwinHoldsTheAnalyticValuesAtCellCentres) {
  test::glContext();
  const brdf::CompiledBrdf ggx = render::loadRenderBrdf(dataPath("brdfs/ggx.brdf").string(), {"alpha=0.3"});
  const std::vector<float> rgb = tabulateMerl(ggx, 1);
  // The analytic BRDF on the CPU side of the test: GGX with Smith G and Schlick F (brdfs/ggx.brdf).
  const auto lambda = [](double a, double z) {
    const double t2 = (1 - z * z) / (z * z);
    return 0.5 * (std::sqrt(1 + a * a * t2) - 1);
  };
  int checked = 0;
  for (int i = 0; i < kMerlThetaH; i += 3)
    for (int j = 0; j < kMerlThetaD; j += 5)
      for (int k = 0; k < kMerlPhiD; k += 11) {
        std::array<double, 3> l, v;
        merlDirections(merlCellCentre(i + 0.5, j + 0.5, k + 0.5), l, v);
        const std::size_t c = merlCell(i, j, k) * 3;
        if (l[2] <= 0 || v[2] <= 0) continue;
        const double a = 0.3, hz = std::cos(merlCellCentre(i + 0.5, 0, 0).thetaH);
        const double d = a * a / (M_PI * std::pow(hz * hz * (a * a - 1) + 1, 2));
        const double vh = std::cos(merlCellCentre(0, j + 0.5, 0).thetaD);
        const double f = 0.04 + 0.96 * std::pow(1 - vh, 5);
        const double g = 1 / (1 + lambda(a, l[2]) + lambda(a, v[2]));
        const double expected = d * g * f / (4 * l[2] * v[2]);
        ASSERT_NEAR(rgb[c], expected, 2e-3 * expected + 1e-6) << i << " " << j << " " << k;
        ++checked;
      }
  EXPECT_GT(checked, 1000);
}

TEST(MeasuredGpu, TabulatedSamplingPassesTheSamplerChecks) {
  test::glContext();
  const brdf::CompiledBrdf ggx = render::loadRenderBrdf(dataPath("brdfs/ggx.brdf").string(), {"alpha=0.3"});
  const fs::path p = tempPath("ggx.binary"), cache = tempPath("ggx.sampling");
  writeMerlFile(p.string(), tabulateMerl(ggx, 2));
  const brdf::CompiledBrdf twin = loadMeasuredBrdf(p.string(), {MeasuredSampling::Tabulated, cache.string()});
  EXPECT_TRUE(fs::exists(cache));
  brdf::CheckOptions o;
  o.sampleWidth = 256;  // 65536 samples per case: enough to see a wrong pdf, fast
  const brdf::CheckReport report = brdf::runCheck(twin, o);
  for (const auto& c : report.cases) {
    EXPECT_FALSE(c.failed()) << c.viewAngle << " p " << c.pValue << " integral " << c.pdfIntegral << " mismatch "
                             << c.mismatchShare;
    EXPECT_NEAR(c.pdfIntegral, 1.0, 1e-2) << c.viewAngle;
  }
  // The cache is read back, not rebuilt: same distribution from the file.
  const brdf::CompiledBrdf again = loadMeasuredBrdf(p.string(), {MeasuredSampling::Tabulated, cache.string()});
  EXPECT_EQ(again.sourceHash, twin.sourceHash);
  fs::remove(p);
  fs::remove(cache);
}

TEST(MeasuredGpu, MitLookupFindsTheCpuCellAtRandomDirections) {
  test::glContext();
  const MitDims d{9, 7, 36, 24};
  std::vector<float> rgb(d.cells() * 3);
  for (int ti = 0; ti < d.thetaIn; ++ti)
    for (int to = 0; to < d.thetaOut; ++to)
      for (int pd = 0; pd < d.phiDiff; ++pd)
        for (int pi = 0; pi < d.phiIn; ++pi) {
          const std::size_t c = mitCell(d, ti, to, pd, pi) * 3;
          rgb[c] = float(ti * d.thetaOut + to), rgb[c + 1] = float(pd), rgb[c + 2] = float(pi);
        }
  const fs::path p = tempPath("indices.dat");
  writeMitFile(p.string(), d, rgb);
  const brdf::CompiledBrdf b = loadMeasuredBrdf(p.string());
  fs::remove(p);
  const Vec n = {0.0f, 0.6f, 0.8f}, x = {1.0f, 0.0f, 0.0f}, y = {0.0f, 0.8f, -0.6f};
  const int side = 128;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> l(side * side * 4, 0.0f), v(side * side * 4, 0.0f);
  for (std::size_t i = 0; i < std::size_t(side) * side; ++i)
    for (auto* w : {&l, &v}) {
      Vec q;
      float len;
      do {
        q = {u(rng), u(rng), u(rng)};
        len = std::sqrt(dot(q, q));
      } while (len > 1 || len < 1e-3f);
      for (int c = 0; c < 3; ++c) (*w)[4 * i + c] = q[c] / len;
    }
  const std::vector<float> g = gpuValues(b, l, v, side, n, x, y);
  int exact = 0, near = 0, lit = 0;
  for (std::size_t i = 0; i < std::size_t(side) * side; ++i) {
    const Vec L = {l[4 * i], l[4 * i + 1], l[4 * i + 2]}, V = {v[4 * i], v[4 * i + 1], v[4 * i + 2]};
    const auto c = mitCellOf(d, {dot(L, x), dot(L, y), dot(L, n)}, {dot(V, x), dot(V, y), dot(V, n)});
    const float cpu[3] = {c ? float(c->thetaIn * d.thetaOut + c->thetaOut) : 0.0f, c ? float(c->phiDiff) : 0.0f,
                          c ? float(c->phiIn) : 0.0f};
    lit += c.has_value();
    int off = 0;
    for (int k = 0; k < 3; ++k) off += g[4 * i + k] != cpu[k];
    if (off == 0)
      ++exact;
    else
      ++near;  // a direction on a bin edge (theta: adjacent values; phi: may wrap)
  }
  EXPECT_GT(lit, side * side / 8);
  EXPECT_GE(exact, side * side - side * side / 200) << near;
}
