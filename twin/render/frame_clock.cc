#include "twin/render/frame_clock.h"

#include <cmath>
#include <stdexcept>

namespace ddp::twin::render {

FrameClock::FrameClock(double fps, double timestep) : fps_(fps), timestep_(timestep) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("fps must be > 0");
  if (!(timestep > 0.0) || !std::isfinite(timestep)) {
    throw std::invalid_argument("timestep must be > 0");
  }
}

std::int64_t FrameClock::StepOfFrame(std::int64_t k) const {
  // k / (fps · dt) in one division: the exact ratio rounds the same way for every k
  return std::llround(static_cast<double>(k) / (fps_ * timestep_));
}

std::int64_t FrameClock::StepAt(double t) const { return std::llround(t / timestep_); }

std::int64_t FrameClock::FirstFrameAtOrAfter(std::int64_t step) const {
  // a guess from the inverse map, then fixed up against StepOfFrame's own rounding
  std::int64_t k =
      static_cast<std::int64_t>(std::floor((static_cast<double>(step) - 0.5) * fps_ * timestep_));
  if (k < 0) k = 0;
  while (k > 0 && StepOfFrame(k - 1) >= step) --k;
  while (StepOfFrame(k) < step) ++k;
  return k;
}

std::int64_t FrameClock::FrameCount(double duration) const {
  if (!(duration > 0.0)) return 0;
  return static_cast<std::int64_t>(std::ceil(duration * fps_ - 1e-9));
}

}  // namespace ddp::twin::render
