#include "twin/episode/episode.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bridge/core/drive_command.h"
#include "bridge/link/vesc_link.h"
#include "bridge/vesc/vesc_values.h"
#include "planner/io/plan_json.h"
#include "planner/stack/autonomy_stack.h"
#include "planner/stack/stack_rates.h"
#include "twin/car/car_config.h"
#include "twin/car/car_link.h"
#include "twin/episode/ego_source.h"
#include "twin/episode/metrics_recorder.h"
#include "twin/episode/stack_setup.h"
#include "twin/sense/agent_sensor.h"
#include "twin/world/world.h"

namespace ddp::twin {

namespace {

using Clock = std::chrono::steady_clock;

// Physics steps per tracking tick: the tracking rate must divide the physics rate.
int StepsPerTrack(double track_rate_hz, double timestep) {
  const std::optional<int> n = planner::WholePeriods(1.0 / (track_rate_hz * timestep));
  if (!n) {
    throw std::invalid_argument("track rate must be a whole number of physics steps (timestep " +
                                std::to_string(timestep) + " s)");
  }
  return *n;
}

// Tracking ticks of a run of duration s at rate_hz, counted in 64 bits: an int overflowed at
// duration 42949673 s (50 Hz), wrapping to a run of 0 cycles. More ticks than a double counts
// exactly (2^53) is no run at all.
std::int64_t TrackTicks(double duration, double rate_hz) {
  const double ticks = std::ceil(duration * rate_hz - 1e-9);
  if (!(ticks >= 0.0 && ticks <= 9007199254740992.0)) {
    throw std::invalid_argument("duration " + std::to_string(duration) + " s at " +
                                std::to_string(rate_hz) + " Hz: not a countable number of ticks");
  }
  return static_cast<std::int64_t>(ticks);
}

// What identifies a run in its metrics: scenario, planner, truth, seed, bridge and estimate.
RunMetrics RunIdentity(const Scenario& sc, const EpisodeOptions& opt, std::uint64_t seed,
                       const EgoSource& ego) {
  RunMetrics id;
  id.scenario = sc.name;
  id.planner = planner::ToString(opt.planner);
  id.truth = sc.TruthMap();
  id.seed = seed;
  id.bridge = opt.bridge.ToString();
  id.estimate = ego.Describe();
  for (const ScenarioAgent& a : sc.agents) id.margins_m[a.name] = a.margin;
  return id;
}

// The link's time: simulated in lock-step (so runs stay deterministic), the wall clock with
// --realtime (a real controller's deadlines are in real seconds).
bridge::VescLink::Clock LinkClock(bool realtime, const World& world, Clock::time_point start) {
  if (realtime) {
    return [start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  }
  return [&world] { return world.time(); };
}

}  // namespace

RunMetrics RunEpisode(const Scenario& sc, const std::filesystem::path& models_dir,
                      const EpisodeOptions& opt) {
  const auto wall_start = Clock::now();
  const CarConfig car = LoadCarConfig(models_dir / "car.yaml");
  WorldOptions world_options;
  world_options.world_scale = car.geometry.world_scale;
  world_options.visual_bodies = opt.drawn;
  World world(models_dir, sc.scene_file, sc.Bodies(), world_options);
  const int steps_per_track = StepsPerTrack(opt.rates.track_rate_hz, world.timestep());

  // the world: agents on their true scripts from t = 0 (the first observation sees them
  // there), the ego at the start of its path
  planner::StackConfig config = MakeStackConfig(sc, car, opt);
  std::vector<planner::AgentMotion> truths;  // what the metrics read the agents' velocities from
  for (int i = 0; i < static_cast<int>(sc.agents.size()); ++i) {
    truths.push_back(DeviateMotion(sc.agents[i].Truth().Motion(), opt.truth_deviation));
    world.SetAgentMotion(i, truths.back());
  }
  world.Reset(config.start.pose, sc.ego.speed);
  // before the link: rates that do not divide fail here, not after a handshake
  planner::AutonomyStack stack(std::move(config));
  // the car: VESC frames to the emulator (or the real car), the bridge, the autonomy stack.
  // Lock-step runs keep the link on simulated time, so they stay deterministic.
  // the real car is always paced: lock-step would burst a run's frames at its controller
  const bool realtime = opt.realtime || opt.bridge.real_car();
  CarLink car_link(opt.bridge, car, world, LinkClock(realtime, world, wall_start), opt.vesc);
  if (opt.on_frame) {
    car_link.SetFrameTap(
        [&opt, &world](bridge::TransportTap::Direction d, std::span<const std::uint8_t> bytes) {
          opt.on_frame(d, bytes, world.time());
        });
  }
  car_link.Connect();
  // what the twin measures: perception of the agents and of the ego, the metrics on the truth
  const std::uint64_t seed = opt.seed ? *opt.seed : sc.seed.value_or(0);
  AgentSensor sensor(sc.observation_noise, seed);
  LocalisationSettings localisation = sc.localisation;
  if (opt.perfect_localisation) localisation.perfect = true;
  const std::unique_ptr<EgoSource> ego =
      MakeEgoSource(opt.bridge.real_car(), sc.ego.path, localisation, seed);
  MetricsRecorder metrics(RunIdentity(sc, opt, seed, *ego), opt.rates.plan_rate_hz);

  double s_start = 0.0, s_now = 0.0;
  std::optional<std::string> lost;
  bridge::ControllerStop controller_stop = bridge::ControllerStop::kNone;
  const std::int64_t total_tracks = TrackTicks(sc.duration, opt.rates.track_rate_hz);
  if (opt.on_step) opt.on_step(world, world.time());
  for (std::int64_t tick = 0; tick <= total_tracks; ++tick) {
    const double now = world.time();
    EgoTruth truth;
    // the car's half of the tick: its odometry in, the stack's command out (none: the end)
    const auto decide = [&](const std::optional<bridge::Odometry>& odometry)
        -> std::optional<bridge::DriveCommand> {
      truth = world.Ego();
      const EgoSource::Reading reading = ego->Sense(now, truth, stack.watch());
      s_now = reading.s;
      if (tick == 0) s_start = s_now;
      if (s_now >= sc.ego.goal) {
        metrics.OnGoal(now);
        return std::nullopt;
      }
      if (tick == total_tracks) return std::nullopt;
      planner::TickInput in{now, reading.localisation, odometry, {}};
      if (stack.PlansThisTick()) in.observations = sensor.ObserveAll(world);
      if (opt.amend_input) opt.amend_input(now, in);
      if (opt.on_input) opt.on_input(in, now);
      const bridge::DriveCommand cmd = stack.Tick(in);
      if (opt.on_stack) opt.on_stack(stack, now);
      return cmd;
    };
    // a stop (a signal) ends the run as a lost link does: the car is told to brake
    if (opt.stop) {
      if (std::optional<std::string> why = opt.stop()) {
        car_link.Stop(*why);
        lost = std::move(why);
        break;
      }
    }
    std::optional<bridge::DriveCommand> cmd;
    try {
      cmd = car_link.Tick(decide);
    } catch (const bridge::LinkLostError& e) {
      lost = e.status().reason;
      controller_stop = e.status().controller_stop;
      break;
    }
    if (!cmd) break;
    if (stack.watch().planned) {
      const planner::StackWatch& w = stack.watch();
      metrics.OnPlan(w.plan, now, truth.speed);
      if (opt.on_plan) opt.on_plan(planner::PlanToJson(w.plan), now);
    }
    ego->Mirror(world, stack.watch(), cmd->steering);
    // the emulated car steps with the physics (the world's controller)
    for (int k = 0; k < steps_per_track; ++k) {
      const StepReport step = world.Step(1);
      metrics.OnStep(step, TrafficNow(world, truths));
      if (opt.on_step) opt.on_step(world, world.time());
    }
    metrics.OnTick(world.Ego().speed, TrafficNow(world, truths));
    if (opt.on_tick) opt.on_tick(world, world.time());
    if (realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(world.time())));
    }
  }
  if (lost) metrics.OnLinkLost(*lost);
  const planner::Horizon& h = stack.horizon();
  RunMetrics m = metrics.Finish(s_now - s_start, world.time(), h.steps * h.dt, stack.solver(),
                                std::chrono::duration<double>(Clock::now() - wall_start).count());
  if (controller_stop != bridge::ControllerStop::kNone) {
    m.controller_stop =
        controller_stop == bridge::ControllerStop::kKillSwitch ? "kill switch" : "command timeout";
  }
  for (const auto& [code, replies] : car_link.link().fault_replies()) {
    m.vesc_faults[bridge::VescFaultText(code)] = replies;
  }
  return m;
}

}  // namespace ddp::twin
