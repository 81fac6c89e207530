#pragma once

/// @file
/// Which physics step each video frame belongs to. Frame k shows time k / fps; the physics
/// state exists only at steps n · timestep, so frame k takes the step nearest its time.
/// Sampling at physics-step resolution (not at control ticks) keeps frame gaps even: at
/// 30 fps and 2 ms steps they are 32 or 34 ms, where 50 Hz ticks would give 20 or 40.

#include <cstdint>

namespace ddp::twin::render {

/// The frame rates a clip accepts (`--fps`, README "Clips"). Below 1 fps a frame's physics
/// step, k / (fps · timestep), leaves the 64-bit range after a few frames (1e-20 fps: step
/// 5e22 at frame 1) and FirstFrameAtOrAfter's search never ends; above 240 every frame is a
/// duplicate of its neighbour at the usual 2 ms step.
inline constexpr double kMinClipFps = 1.0;
inline constexpr double kMaxClipFps = 240.0;

/// Maps frames to physics steps for one clip. Cheap to copy.
class FrameClock final {
 public:
  /// fps > 0 and timestep > 0 (s); throws std::invalid_argument otherwise.
  FrameClock(double fps, double timestep);

  /// The physics step nearest time k / fps.
  std::int64_t StepOfFrame(std::int64_t k) const;
  /// The physics step of simulated time t (nearest step).
  std::int64_t StepAt(double t) const;
  /// The first frame whose step is >= step.
  std::int64_t FirstFrameAtOrAfter(std::int64_t step) const;
  /// Frames in a clip of `duration` seconds: frame k covers [k / fps, (k + 1) / fps), so a
  /// clip holds the frames that start before its end, ceil(duration · fps) (to 1e-9).
  std::int64_t FrameCount(double duration) const;
  /// Exact time of frame k (s).
  double TimeOfFrame(std::int64_t k) const { return static_cast<double>(k) / fps_; }

  double fps() const { return fps_; }
  double timestep() const { return timestep_; }

 private:
  double fps_;
  double timestep_;
};

}  // namespace ddp::twin::render
