#pragma once
// brdf-render's progress on stderr, only when it is a terminal and not --quiet:
// `[#####.....] pass 3/10  192 spp  1.2 s  ETA 2.8 s`, redrawn in place.
#include <string>

namespace ibl::render {

class ProgressBar {
 public:
  // enabled: the caller's choice; the bar also stays silent when stderr is not a terminal.
  ProgressBar(bool enabled, std::string label, int passes, int samplesPerPass);
  ~ProgressBar();  // ends the line if anything was drawn
  void update(int passesDone, double seconds);
  bool enabled() const { return enabled_; }

  // The text of one update (no carriage return), for tests; passes 0: not known ahead.
  static std::string line(const std::string& label, int passesDone, int passes, int samplesPerPass, double seconds);

 private:
  bool enabled_;
  bool drawn_ = false;
  std::string label_;
  int passes_, samplesPerPass_;
};

}  // namespace ibl::render
