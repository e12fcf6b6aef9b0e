// The sobol sampler's environment walk (libcommon/envmap/env_walk.hpp, shaders/env/env_walk.glsl):
// a Hilbert order over each face, a cumulative sum of the alias table's exact shares along it,
// and its inversion, on the CPU and bit for bit on the GL driver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/random.hpp"
#include "envmap/alias_table.hpp"
#include "envmap/env_walk.hpp"
#include "gl/env_walk_texture.hpp"
#include "gl/fullscreen.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/render_target.hpp"
#include "gl_test_context.hpp"

using namespace ibl;

namespace {

using u128 = unsigned __int128;

u128 prefixOf(const EnvWalkEntry& e) {
  return (u128(e[0]) << 64) | (u128(e[1]) << 32) | e[2];
}

// A sky of dynamic range 1e9 with black texels, a sun and a zero-weight face.
std::vector<float> weights(int faceSize) {
  std::vector<float> w(std::size_t(6) * faceSize * faceSize);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const std::uint32_t r = rng::pcg4d({static_cast<std::uint32_t>(k), 7u, 0u, 0u})[0];
    w[k] = (r % 5 == 0) ? 0.0f : 1.0f + static_cast<float>(r % 1000);
  }
  w[w.size() / 3] = 1e9f;
  std::fill(w.begin() + faceSize * faceSize, w.begin() + 2 * faceSize * faceSize, 0.0f);
  return w;
}

// The smallest v (as three words) whose t = floor(v n / 2^32) reaches prefix p: ceil(p 2^32 / n).
std::array<std::uint32_t, 3> firstV(u128 p, std::uint32_t n) {
  const u128 v = ((p << 32) + n - 1) / n;
  return {static_cast<std::uint32_t>(v >> 64), static_cast<std::uint32_t>(v >> 32), static_cast<std::uint32_t>(v)};
}

}  // namespace

TEST(EnvWalk, OrderVisitsEveryTexelOnceAlongNeighbours) {
  for (int f : {1, 2, 8, 6, 13}) {
    const std::vector<std::uint32_t> order = envWalkOrder(f);
    std::vector<std::uint32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::uint32_t> all(std::size_t(6) * f * f);
    std::iota(all.begin(), all.end(), 0u);
    ASSERT_EQ(sorted, all) << "face size " << f;
    // On a power-of-two face the curve steps to a 4-neighbour every time (a compact patch per
    // interval); faces follow one another in order.
    if ((f & (f - 1)) != 0) continue;
    for (std::size_t h = 1; h < order.size(); ++h) {
      const int fa = static_cast<int>(order[h - 1]) / (f * f), fb = static_cast<int>(order[h]) / (f * f);
      ASSERT_LE(fa, fb);
      if (fa != fb) continue;
      const int a = static_cast<int>(order[h - 1]) % (f * f), b = static_cast<int>(order[h]) % (f * f);
      EXPECT_EQ(std::abs(a % f - b % f) + std::abs(a / f - b / f), 1) << "face size " << f << " step " << h;
    }
  }
}

TEST(EnvWalk, EachTexelsIntervalIsExactlyItsAliasShare) {
  constexpr int kFace = 8;
  const AliasCells table = buildAliasTable(weights(kFace));
  const std::vector<EnvWalkEntry> walk = buildEnvWalk(table, kFace);
  const std::vector<AliasUnits> shares = aliasShares(table);
  const auto n = static_cast<std::uint32_t>(walk.size());
  ASSERT_EQ(walk.size(), table.size());
  EXPECT_EQ(prefixOf(walk[0]), 0u);
  for (std::size_t h = 0; h + 1 < walk.size(); ++h)
    ASSERT_TRUE(prefixOf(walk[h + 1]) - prefixOf(walk[h]) == shares[walk[h][3]]) << "entry " << h;
  EXPECT_TRUE(prefixOf(walk.back()) + shares[walk.back()[3]] == u128(n) << 64);
  // The first v of each non-empty interval selects its texel, the last v before it the entry
  // before (the previous non-empty one): the intervals are where they should be, to the unit.
  std::uint32_t previous = n;
  int nonEmpty = 0;
  for (std::uint32_t h = 0; h < n; ++h) {
    if (shares[walk[h][3]] == 0) continue;
    ++nonEmpty;
    const u128 p = prefixOf(walk[h]);
    std::array<std::uint32_t, 3> v = firstV(p, n);
    EXPECT_EQ(envWalkTexel(walk, v), walk[h][3]) << "entry " << h;
    if (p > 0 && previous < n) {
      const u128 below = ((u128(v[0]) << 64) | (u128(v[1]) << 32) | v[2]) - 1;
      v = {static_cast<std::uint32_t>(below >> 64), static_cast<std::uint32_t>(below >> 32),
           static_cast<std::uint32_t>(below)};
      EXPECT_EQ(envWalkTexel(walk, v), walk[previous][3]) << "entry " << h;
    }
    previous = h;
  }
  EXPECT_LT(nonEmpty, static_cast<int>(n));  // black texels and a black face: empty intervals exist
  EXPECT_EQ(envWalkTexel(walk, {~0u, ~0u, ~0u}), walk[previous][3]);
}

TEST(EnvWalk, ShaderPicksTheSameTexelsAsTheCpuTwin) {
  test::glContext();
  constexpr int kFace = 8, kWidth = 128, kHeight = 64;
  EnvDistribution dist;
  dist.info.faceSize = kFace;
  dist.info.sampledPower = 1.0;
  dist.table = buildAliasTable(weights(kFace));
  const std::vector<EnvWalkEntry> walk = buildEnvWalk(dist.table, kFace);
  const auto n = static_cast<std::uint32_t>(walk.size());
  // Boundary cases: the first v of every entry's interval (empty ones included).
  std::vector<std::array<std::uint32_t, 4>> boundaries;
  for (const EnvWalkEntry& e : walk) {
    const auto v = firstV(prefixOf(e), n);
    boundaries.push_back({v[0], v[1], v[2], 0u});
  }
  const gl::Texture boundaryTexture = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, boundaryTexture.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, static_cast<int>(boundaries.size()), 1, 0, GL_RGBA_INTEGER,
               GL_UNSIGNED_INT, boundaries.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  const gl::EnvWalkTexture texture(dist);
  const gl::ShaderProgram program = gl::loadProgram(gl::kFullscreenVertexShader, "test/env_walk_grid.frag");
  const gl::FloatRenderTarget target(kWidth, kHeight);
  program.use();
  texture.bind(program, 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, boundaryTexture.id());
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.requireUniform("uBoundaries"), 1);
  glUniform1i(program.requireUniform("uBoundaryCount"), static_cast<int>(boundaries.size()));
  glUniform1i(program.requireUniform("uWidth"), kWidth);
  glUniform1i(program.requireUniform("uHeight"), kHeight);
  constexpr std::uint32_t kSeed = 12345u;
  glUniform1ui(program.requireUniform("uSeed"), kSeed);
  target.bind();
  gl::FullscreenTriangle().draw();
  const std::vector<float> px = target.readRgba();
  int mismatches = 0;
  for (std::uint32_t i = 0; i < kWidth * kHeight; ++i) {
    const rng::U4 h = rng::pcg4d({i, kSeed, 0x77616c6bu, 0u});
    std::array<std::uint32_t, 3> v{h[0], h[1], h[2]};
    if (i == 0) v = {0u, 0u, 0u};
    if (i == 1) v = {~0u, ~0u, ~0u};
    if (i >= 2 && i < 2 + boundaries.size()) v = {boundaries[i - 2][0], boundaries[i - 2][1], boundaries[i - 2][2]};
    const std::uint32_t gpu = (static_cast<std::uint32_t>(px[std::size_t(i) * 4]) << 16u) |
                              static_cast<std::uint32_t>(px[std::size_t(i) * 4 + 1]);
    if (gpu != envWalkTexel(walk, v) && ++mismatches <= 5)
      ADD_FAILURE() << "case " << i << ": GPU " << gpu << " CPU " << envWalkTexel(walk, v);
  }
  EXPECT_EQ(mismatches, 0);
  glUseProgram(0);
}
