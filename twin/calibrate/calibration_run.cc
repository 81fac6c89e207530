#include "twin/calibrate/calibration_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <utility>

#include "bridge/core/drive_command.h"
#include "bridge/link/vesc_link.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "twin/io/model_paths.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

using Clock = std::chrono::steady_clock;

// Where the emulated car starts: the street's ground runs x in [-50, 70] m and the longest
// plan allowed (kMaxCalibrationSpeed for its whole length) stays on it.
constexpr double kStartX = -45.0;
// s the emulated car is stepped after the brake: the emulator reads it and the car stops.
constexpr double kBrakeSettleS = 0.5;

// One segment of the plan: from `start` (s after the first command) at `speed`.
struct Segment {
  double start = 0.0;
  double speed = 0.0;
};

std::vector<Segment> Segments(const CalibrationPlan& plan, double* end) {
  std::vector<Segment> out;
  double t = 0.0;
  for (const double v : plan.Sequence()) {
    out.push_back({t, v});
    t += out.size() == 1 ? plan.settle_s : plan.hold_s;
  }
  *end = t;
  return out;
}

// The samples in [from, to) of the link's clock.
std::vector<bridge::Odometry> Window(const std::vector<bridge::Odometry>& samples, double from,
                                     double to) {
  std::vector<bridge::Odometry> out;
  for (const bridge::Odometry& s : samples) {
    if (s.stamp >= from && s.stamp < to) out.push_back(s);
  }
  return out;
}

double MeanSpeed(const std::vector<bridge::Odometry>& samples) {
  double sum = 0.0;
  for (const bridge::Odometry& s : samples) sum += s.speed;
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

// The link's time: simulated in lock-step (runs are deterministic), a steady clock on a car.
bridge::VescLink::Clock LinkClock(bool realtime, const World& world) {
  if (realtime) {
    const Clock::time_point start = Clock::now();
    return [start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  }
  return [&world] { return world.time(); };
}

}  // namespace

std::vector<double> CalibrationPlan::Sequence() const {
  std::vector<double> out;
  for (int r = 0; r < repeats; ++r) out.insert(out.end(), levels.begin(), levels.end());
  return out;
}

CalibrationResult RunCalibration(const CarConfig& car, const std::filesystem::path& models_dir,
                                 const CalibrationOptions& options) {
  const CalibrationPlan& plan = options.plan;
  World world(models_dir, ScenePath(models_dir, "street"), {});
  world.Reset({kStartX, 0.0, 0.0}, 0.0);
  const bool realtime = options.bridge.real_car();
  const bridge::VescLink::Clock clock = LinkClock(realtime, world);
  // a tick is whole physics steps in lock-step, so every poll samples the state it names
  const int steps_per_tick =
      std::max(1, static_cast<int>(std::lround(1.0 / plan.poll_hz / world.timestep())));
  const double period = realtime ? 1.0 / plan.poll_hz : steps_per_tick * world.timestep();
  CarLink link(options.bridge, car, world, clock, options.vesc, period);
  link.Connect();

  CalibrationResult result;
  if (const auto& fw = link.link().firmware()) {
    result.firmware =
        bridge::VescRelease{fw->major, fw->minor}.ToString() + " (hw " + fw->hardware_name + ")";
  }
  double end = 0.0;
  const std::vector<Segment> segments = Segments(plan, &end);
  std::vector<double> sent_at(segments.size(), -1.0);  // when each segment's command went out
  std::vector<bridge::Odometry> samples;
  const double t0 = clock();
  const Clock::time_point wall0 = Clock::now();
  // the brake, then the emulator reads it (the physics steps) before anyone looks
  const auto brake = [&](const std::string& why) {
    link.Stop(why);
    if (link.emulator() != nullptr) {
      world.Step(std::max(1, static_cast<int>(std::lround(kBrakeSettleS / world.timestep()))));
    }
    result.duration_s = clock() - t0;
    if (options.on_end) options.on_end(link);
  };
  try {
    for (std::int64_t tick = 0;; ++tick) {
      const double now = clock();
      if (options.stop) {
        if (std::optional<std::string> why = options.stop()) {
          result.ended_early = std::move(why);
          break;
        }
      }
      if (options.on_tick) options.on_tick(link, now);
      const double since = now - t0;
      if (since >= end) break;
      std::size_t seg = 0;
      while (seg + 1 < segments.size() && segments[seg + 1].start <= since) ++seg;
      if (sent_at[seg] < 0.0) sent_at[seg] = now;
      try {
        link.Tick([&](const std::optional<bridge::Odometry>& odometry) {
          if (odometry) samples.push_back(*odometry);
          return bridge::DriveCommand{segments[seg].speed, 0.0};
        });
      } catch (const bridge::LinkLostError& e) {
        result.ended_early = e.status().reason;
        result.controller_stop = e.status().controller_stop;
        break;
      }
      if (realtime) {
        std::this_thread::sleep_until(
            wall0 + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(static_cast<double>(tick + 1) * period)));
      } else {
        world.Step(steps_per_tick);
      }
    }
  } catch (...) {
    brake("calibration failed");  // the car stops before the error goes on
    throw;
  }
  brake(result.ended_early.value_or("calibration done"));

  // the steps whose hold was complete: a level's command to the next one's
  for (std::size_t i = 1; i + 1 <= segments.size(); ++i) {
    const double from = sent_at[i];
    const double to = i + 1 < segments.size() ? sent_at[i + 1] : t0 + end;
    if (from < 0.0 || (i + 1 < segments.size() && to < 0.0)) break;
    if (i + 1 == segments.size() && result.ended_early) break;
    const double hold_before = i == 1 ? plan.settle_s : plan.hold_s;
    bridge::SpeedStep step;
    step.t_step = from;
    step.initial = MeanSpeed(Window(samples, from - hold_before / 4.0, from));
    step.samples = Window(samples, from, to);
    result.responses.push_back(bridge::FitStepResponse(step));
    result.steps.push_back(std::move(step));
  }
  return result;
}

}  // namespace ddp::twin
