#include "twin/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "bridge/actuator_bridge.h"
#include "bridge/in_process_link.h"
#include "planner/io/plan_json.h"
#include "planner/stack/autonomy_stack.h"
#include "twin/agent_sensor.h"
#include "twin/car_config.h"
#include "twin/metrics_recorder.h"
#include "twin/vesc_emulator.h"
#include "twin/world.h"

namespace ddp::twin {

namespace {

using Clock = std::chrono::steady_clock;

// Steps of the physics clock per control period; the rates must divide the timestep.
int StepsPer(double rate_hz, double timestep, const char* what) {
  const double ratio = 1.0 / (rate_hz * timestep);
  const int n = static_cast<int>(std::lround(ratio));
  if (n < 1 || std::abs(ratio - n) > 1e-6) {
    throw std::invalid_argument(std::string(what) +
                                " must be a whole number of physics steps (timestep " +
                                std::to_string(timestep) + " s)");
  }
  return n;
}

// The stack's configuration for this scenario and car: what the car knows before the run.
planner::StackConfig MakeStackConfig(const Scenario& sc, const CarConfig& car,
                                     const EpisodeOptions& opt) {
  planner::StackConfig c(sc.ego.path);
  c.ego_footprint = {car.geometry.footprint_length, car.geometry.footprint_width,
                     car.geometry.rear_axle_to_centre};
  for (const ScenarioAgent& a : sc.agents) {
    planner::AgentModel model{a.name, {}, {a.length, a.width, 0.0}};
    for (const AgentFuture& f : a.futures) {
      model.hypotheses.push_back({f.name, f.probability, f.Motion()});
    }
    c.agents.push_back(std::move(model));
  }
  c.limits = sc.ego.limits;
  c.weights = sc.ego.weights;
  c.planner = opt.planner;
  c.planner_options.solver = opt.solver;
  c.prediction.observation_noise = sc.observation_noise.position;
  c.tracking.wheelbase = car.calibration.wheelbase;
  c.tracking.max_steering = car.calibration.max_steering_angle;
  c.plan_rate_hz = opt.plan_rate_hz;
  c.track_rate_hz = opt.track_rate_hz;
  c.horizon_s = opt.horizon_s;
  c.planning_margin_m = opt.planning_margin_m;
  const planner::Point2 p0 = sc.ego.path.PointAt(0.0);
  c.start.pose = {p0.x(), p0.y(), sc.ego.path.HeadingAt(0.0)};
  c.start.speed = sc.ego.speed;
  c.start.localised = true;
  return c;
}

}  // namespace

RunMetrics RunEpisode(const Scenario& sc, const std::filesystem::path& models_dir,
                      const EpisodeOptions& opt) {
  const auto wall_start = Clock::now();
  const CarConfig car = LoadCarConfig(models_dir / "car.yaml");
  World world(models_dir, sc.scene_file, sc.Bodies());
  const int steps_per_track = StepsPer(opt.track_rate_hz, world.timestep(), "track rate");
  StepsPer(opt.plan_rate_hz, 1.0 / opt.track_rate_hz, "plan rate");

  // the world: ego at the start of its path, agents on their true scripts
  planner::StackConfig config = MakeStackConfig(sc, car, opt);
  world.Reset(config.start.pose, sc.ego.speed);
  for (int i = 0; i < static_cast<int>(sc.agents.size()); ++i) {
    world.SetAgentMotion(i, sc.agents[i].Truth().Motion());
  }
  // the car: bridge to the (emulated) VESC and the autonomy stack
  bridge::InProcessLink link;
  VescEmulator vesc(car.hardware, link, world);
  bridge::ActuatorBridge actuators(car.calibration, link);
  planner::AutonomyStack stack(std::move(config));
  // what the twin measures: perception of the agents, and the run's metrics on the truth
  const std::uint64_t seed = opt.seed ? *opt.seed : sc.seed.value_or(0);
  AgentSensor sensor(sc.observation_noise, seed);
  RunMetrics identity;
  identity.scenario = sc.name;
  identity.planner = planner::ToString(opt.planner);
  identity.truth = sc.TruthMap();
  identity.seed = seed;
  MetricsRecorder metrics(std::move(identity), opt.plan_rate_hz);

  const planner::Path& path = sc.ego.path;
  double s_start = 0.0, s_now = 0.0;
  vesc.Publish(0.0);
  actuators.ReadOdometry();  // the first sample sets the odometry's time base
  if (opt.on_step) opt.on_step(world, world.time());
  const int total_tracks = static_cast<int>(std::ceil(sc.duration * opt.track_rate_hz - 1e-9));
  for (int tick = 0; tick <= total_tracks; ++tick) {
    const double now = world.time();
    const EgoTruth truth = world.Ego();
    s_now = path.Project({truth.pose.x, truth.pose.y}).s;
    if (tick == 0) s_start = s_now;
    planner::TickInput in{
        now, planner::LocalisationFix{now, truth.pose}, actuators.ReadOdometry(), {}};
    if (s_now >= sc.ego.goal) {
      metrics.OnGoal(now);
      break;
    }
    if (tick == total_tracks) break;

    if (stack.PlansThisTick()) in.observations = sensor.ObserveAll(world);
    actuators.Send(stack.Tick(in));
    if (opt.on_stack) opt.on_stack(stack, now);
    if (stack.watch().planned) {
      const planner::StackWatch& w = stack.watch();
      metrics.OnPlan(w.plan, w.problem.futures.size(), truth.speed);
      if (opt.on_plan) opt.on_plan(planner::PlanToJson(w.plan), now);
    }
    for (int k = 0; k < steps_per_track; ++k) {
      vesc.Apply(world.time());
      metrics.OnStep(world.Step(1));
      if (opt.on_step) opt.on_step(world, world.time());
    }
    vesc.Publish(world.time());
    metrics.OnTick(world.Ego().speed);
    if (opt.on_tick) opt.on_tick(world, world.time());
    if (opt.realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(world.time())));
    }
  }
  const planner::Horizon& h = stack.horizon();
  return metrics.Finish(s_now - s_start, world.time(), h.steps * h.dt, stack.solver(),
                        std::chrono::duration<double>(Clock::now() - wall_start).count());
}

}  // namespace ddp::twin
