#include "render/pass_clock.hpp"

#include "gl/gl.hpp"

namespace ibl::render {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

PassClock::PassClock() {
  glFinish();
  start_ = std::chrono::steady_clock::now();
}

bool PassClock::observe(const PassObserver& observer, int passesDone, long long spp, double extraSeconds,
                        std::function<Accumulation()> read) {
  if (!observer) return true;
  glFinish();
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start_).count() - observerSeconds_;
  const bool more = observer({passesDone, spp, seconds + extraSeconds, std::move(read)});
  observerSeconds_ += since(now);
  return more;
}

double PassClock::seconds() const {
  glFinish();
  return since(start_) - observerSeconds_;
}

}  // namespace ibl::render
