#pragma once
// Sums of per-pixel values over square windows of an image, by a summed-area table: the
// pooling of mis's probes (mis_pixel_allocation, mis_control_variates). Values are doubles;
// the caller keeps anything that could be infinite out of them (a count apart), so sums of
// differences stay finite. Both take a pmr resource: mis's probes keep them in a
// HugePageArena (core/huge_page_arena.hpp).
#include <algorithm>
#include <array>
#include <cstddef>
#include <memory_resource>
#include <vector>

namespace ibl::render {

// A probe's per-pixel sums: row-major, row 0 at the top.
template <typename Pixel>
struct ProbeGrid {
  int width = 0, height = 0;
  std::pmr::vector<Pixel> pixels;
};

template <std::size_t N>
class WindowSums {
 public:
  using Values = std::array<double, N>;

  // values(x, y) gives pixel (x, y)'s N values.
  template <typename Of>
  WindowSums(int width, int height, Of values, std::pmr::memory_resource* memory = std::pmr::get_default_resource())
      : w_(width), h_(height), table_(static_cast<std::size_t>(width + 1) * (height + 1), memory) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const Values v = values(x, y);
        Values& t = at(x + 1, y + 1);
        for (std::size_t k = 0; k < N; ++k) t[k] = v[k] + at(x, y + 1)[k] + at(x + 1, y)[k] - at(x, y)[k];
      }
  }

  // The sums over [x - r, x + r] x [y - r, y + r], clipped to the image.
  Values window(int x, int y, int r) const {
    const int x0 = std::max(0, x - r), x1 = std::min(w_, x + r + 1);
    const int y0 = std::max(0, y - r), y1 = std::min(h_, y + r + 1);
    Values s{};
    for (std::size_t k = 0; k < N; ++k) s[k] = at(x1, y1)[k] - at(x0, y1)[k] - at(x1, y0)[k] + at(x0, y0)[k];
    return s;
  }

 private:
  Values& at(int x, int y) { return table_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
  const Values& at(int x, int y) const { return table_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
  int w_, h_;
  std::pmr::vector<Values> table_;
};

}  // namespace ibl::render
