#pragma once
// Draws of the convolution sized by what each draw really costs under llvmpipe's loop limit
// (docs/brdf-render.md, "Passes and draws"). llvmpipe runs an aligned block of
// kLaneBlockWidth x kLaneBlockHeight pixels (window coordinates) in lockstep under one loop
// counter, which advances once per iteration while any of the block's lanes is in the loop
// and stops every loop silently at 65535 (measured: tests/unit/gl_lane_probe_test). So a
// block's cost at a texel is the most any of its lanes spends there. On the CPU, from each
// pixel's mirror direction, the plan lists per block the texels some lane subdivides ("near"
// texels, with the largest K and flat-test T of those lanes, the shader's radius test mirrored
// with a margin); every other texel costs the block 1. Each block then walks the list on its
// own: a draw gives every block its own cursor range (texel, sub-cell row) to (texel, row),
// as long as fits the budget, so a texel of large K splits into rows only where it is near,
// and far texels go by the tens of thousands. Same sums per pixel as the bound's plan.
#include <optional>
#include <vector>

#include "render/convolution/convolution_definition.hpp"
#include "render/convolution/convolution_pixels.hpp"
#include "render/convolution/convolution_texels.hpp"

namespace ibl::render {

// The lane block of one llvmpipe fragment-shader invocation, measured (gl_lane_probe_test).
inline constexpr int kLaneBlockWidth = 4;
inline constexpr int kLaneBlockHeight = 2;

// Added to the shader's radius test (radians): the float acos near the test's angle is within
// 1e-4 of the double one for test angles above 5e-3 (the smallest texel half-angle at F = 2048
// is 4.9e-4, where it is within 8e-4).
inline constexpr double kRadiusMargin = 2e-3;
// The plan is not built when the lanes' caps (lobe radius + the largest texel half-angle) cover on
// average more than this share of the sphere: ward_xy 1e-3 x 0.5 (radius 1.72 rad) at 16x16 has
// ~60% of blocks x texels near, and building its lists took 0.9 s of a 17 s render for no fewer
// iterations.
inline constexpr double kMaxNearShare = 0.25;
// N.V within this of a band's lower cosine: the pixel may be in either band.
inline constexpr double kBandMargin = 1e-5;

// A texel some lane of a block gives K x K: the largest K and flat-test T (0: none) of those lanes.
struct NearTexel {
  int index = 0;
  int cells = 1;
  int testCells = 0;
};

// Loop iterations a block spends on one texel it visits rows [r0, r1) of (R = r1 - r0 rows):
// 1 (its pass of the texel loop) + the flat test's (T (T + 2) + 2; 2 when no lane runs it) +
// the rows' R (K + 2) + 2. llvmpipe's count, measured (tests/unit/gl_lane_probe_test): a loop
// costs one pass per iteration plus an exit pass, each pass 1 plus the loops in its body, and a
// loop no lane enters still costs its exit pass (and its inner loops').
long long nearTexelIterations(const NearTexel& t, int rows);
// A texel no lane of the block subdivides: 1 + the two unused loops' 2 each (5); the texel
// loop's exit pass costs the same.
long long farTexelIterations();

// A block's position in the list: texel `texel` from sub-cell row `row`.
struct Cursor {
  long long texel = 0;
  int row = 0;
  bool operator==(const Cursor&) const = default;
};

// The iterations a block with these near texels (sorted by index) spends on the draw from
// `from` to `to` (the shader's loop over texels from.texel..to.texel, rows as the cursors say,
// with its exit test). For tests and the plan's own checks.
long long drawIterations(const std::vector<NearTexel>& near, Cursor from, Cursor to);

// The farthest cursor a block starting at `from` reaches within `budget` iterations, not beyond
// `end` (a cursor at row 0); at least one row or texel past `from` when from != end.
Cursor advance(const std::vector<NearTexel>& near, Cursor from, Cursor end, long long budget);

class ConvolutionDrawPlan {
 public:
  // Per block near texels of `list` for `pixels` (window coordinates of a width x height target).
  // nullopt when that would cost more than maxLaneTests lane-texel tests, or more than
  // kMaxNearShare of the texels may be near the blocks (a lobe radius so wide that nearly every
  // texel is near every lane: the bound's plan is as good there).
  static std::optional<ConvolutionDrawPlan> build(const ConvolutionDefinition& d, const TexelList& list,
                                                  const std::vector<ShadingPixel>& pixels, int width, int height,
                                                  long long maxLaneTests = 40'000'000);

  int blocksWide() const { return blocksWide_; }
  int blocksHigh() const { return blocksHigh_; }
  const std::vector<NearTexel>& near(int block) const { return near_[block]; }
  // Sum over the blocks of their near texels.
  long long nearCount() const;

  // Every block starts texels [begin, end) at row 0.
  void startRange(long long begin, long long end);
  // The next draw under `budget` iterations per block: per block (texel, row, texel, row) from
  // and to, in block order (row-major from the bottom). False when every block is at the end.
  bool nextDraw(long long budget, std::vector<int>& cursors);
  // The most texels one block's cursor range spanned in a draw so far.
  long long widestDraw() const { return widest_; }

 private:
  int blocksWide_ = 0, blocksHigh_ = 0;
  std::vector<std::vector<NearTexel>> near_;
  std::vector<Cursor> at_;
  Cursor end_;
  long long widest_ = 0;
};

}  // namespace ibl::render
