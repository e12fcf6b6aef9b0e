#include "render/session/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace ibl::render {

ProgressBar::ProgressBar(bool enabled, std::string label, int passes, int samplesPerPass)
    : enabled_(enabled && isatty(STDERR_FILENO)),
      label_(std::move(label)),
      passes_(passes),
      samplesPerPass_(samplesPerPass) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::cerr << "\n";
}

std::string ProgressBar::line(const std::string& label, int done, int passes, int samplesPerPass, double seconds) {
  constexpr int kWidth = 20;
  char numbers[128];
  if (passes <= 0) {
    // The pass count is not known ahead (convolution --passes auto): no bar, no ETA.
    std::snprintf(numbers, sizeof numbers, "pass %d  %.1f s", done, seconds);
    return label + " " + numbers;
  }
  const int filled = done * kWidth / passes;
  const double eta = done > 0 ? seconds / done * (passes - done) : 0;
  std::snprintf(numbers, sizeof numbers, "] pass %d/%d  %lld spp  %.1f s  ETA %.1f s", done, passes,
                static_cast<long long>(done) * samplesPerPass, seconds, eta);
  return label + " [" + std::string(filled, '#') + std::string(kWidth - filled, '.') + numbers;
}

void ProgressBar::update(int passesDone, double seconds) {
  if (!enabled_) return;
  std::cerr << "\r" << line(label_, passesDone, passes_, samplesPerPass_, seconds) << "\x1b[K" << std::flush;
  drawn_ = true;
}

}  // namespace ibl::render
