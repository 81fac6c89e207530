#include "twin/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "bridge/actuator_bridge.h"
#include "bridge/in_process_link.h"
#include "planner/plan_json.h"
#include "planner/prediction.h"
#include "planner/speed_planner.h"
#include "planner/st_geometry.h"
#include "planner/tracking_controller.h"
#include "twin/car_config.h"
#include "twin/vesc_emulator.h"
#include "twin/world.h"

namespace ddp::twin {

namespace {

using Clock = std::chrono::steady_clock;

bridge::AckermannCalibration BridgeCalibration(const CarCalibration& c) {
  bridge::AckermannCalibration b;
  b.speed_to_erpm_gain = c.speed_to_erpm_gain;
  b.speed_to_erpm_offset = c.speed_to_erpm_offset;
  b.steering_angle_to_servo_gain = c.steering_angle_to_servo_gain;
  b.steering_angle_to_servo_offset = c.steering_angle_to_servo_offset;
  b.servo_min = c.servo_min;
  b.servo_max = c.servo_max;
  b.erpm_min = -c.erpm_limit;
  b.erpm_max = c.erpm_limit;
  b.wheelbase = c.wheelbase;
  return b;
}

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

// What the twin observes of an agent: its pose, with optional Gaussian noise (seeded).
class AgentObserver {
 public:
  AgentObserver(const ObservationNoise& noise, std::uint64_t seed) : noise_(noise), rng_(seed) {}
  planner::AgentObservation Observe(const planner::Pose2& pose, double speed, double t) {
    planner::AgentObservation o{t, pose.x, pose.y, speed};
    if (noise_.position > 0) {
      std::normal_distribution<double> n(0.0, noise_.position);
      o.x += n(rng_);
      o.y += n(rng_);
    }
    return o;
  }

 private:
  ObservationNoise noise_;
  std::mt19937_64 rng_;
};

}  // namespace

RunMetrics RunEpisode(const Scenario& sc, const std::filesystem::path& models_dir,
                      const EpisodeOptions& opt) {
  const auto wall_start = Clock::now();
  const CarConfig car = LoadCarConfig(models_dir / "car.yaml");
  World world(models_dir, sc.scene_file, sc.Bodies());
  const double dt_phys = world.timestep();
  const int steps_per_track = StepsPer(opt.track_rate_hz, dt_phys, "track rate");
  const int tracks_per_plan = StepsPer(opt.plan_rate_hz, 1.0 / opt.track_rate_hz, "plan rate");
  const planner::Horizon horizon{1.0 / opt.plan_rate_hz,
                                 static_cast<int>(std::lround(opt.horizon_s * opt.plan_rate_hz))};

  // the world: ego at the start of its path, agents on their true scripts
  const planner::Path& path = sc.ego.path;
  const planner::Point2 p0 = path.PointAt(0.0);
  world.Reset({p0.x(), p0.y(), path.HeadingAt(0.0)}, sc.ego.speed);
  for (int i = 0; i < static_cast<int>(sc.agents.size()); ++i) {
    world.SetAgentMotion(i, sc.agents[i].Truth().Motion());
  }

  // the stack: bridge to the (emulated) VESC, planner, prediction, tracking
  bridge::InProcessLink link;
  VescEmulator vesc(car.hardware, link, world);
  bridge::ActuatorBridge actuators(BridgeCalibration(car.calibration), link);
  planner::PlannerOptions popt;
  popt.solver = opt.solver;
  planner::SpeedPlanner speed_planner(popt);
  planner::TrackingParams tparams;
  tparams.wheelbase = car.calibration.wheelbase;
  tparams.max_steering = car.calibration.max_steering_angle;
  planner::TrackingController tracker(path, tparams);

  planner::PredictionParams pred;
  pred.observation_noise = sc.observation_noise.position;
  std::vector<planner::AgentBelief> beliefs;
  std::vector<planner::Footprint> agent_fp;
  for (const ScenarioAgent& a : sc.agents) {
    std::vector<planner::Hypothesis> hyps;
    for (const AgentFuture& f : a.futures) hyps.push_back({f.name, f.probability, f.Motion()});
    beliefs.emplace_back(a.name, std::move(hyps), pred);
    agent_fp.push_back({a.length, a.width, 0.0});
  }
  const planner::Footprint ego_fp{car.geometry.footprint_length, car.geometry.footprint_width,
                                  car.geometry.rear_axle_to_centre};
  const std::uint64_t seed = opt.seed ? *opt.seed : sc.seed.value_or(0);
  AgentObserver observer(sc.observation_noise, seed);

  RunMetrics m;
  m.scenario = sc.name;
  m.planner = planner::ToString(opt.planner);
  m.truth = sc.TruthMap();
  m.seed = seed;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  m.min_speed_mps = std::numeric_limits<double>::infinity();
  m.min_decision_time_s = std::numeric_limits<double>::infinity();
  std::vector<double> plan_ms;
  std::vector<double> speeds_10hz;

  planner::SpeedPlan speed_plan;
  speed_plan.dt = horizon.dt;
  speed_plan.v = Eigen::VectorXd::Constant(horizon.steps + 1, sc.ego.speed);
  double planned_a_next = 0.0;  // the last plan's acceleration one step ahead
  double s_start = 0.0, s_now = 0.0;
  vesc.Publish(0.0);
  actuators.ReadOdometry();  // the first sample sets the odometry's time base

  const int total_tracks = static_cast<int>(std::ceil(sc.duration * opt.track_rate_hz - 1e-9));
  for (int tick = 0; tick <= total_tracks; ++tick) {
    const double now = world.time();
    const EgoState ego = world.Ego();
    s_now = path.Project({ego.pose.x, ego.pose.y}).s;
    if (tick == 0) s_start = s_now;
    const std::optional<bridge::Odometry> odo = actuators.ReadOdometry();
    const double v_meas = odo ? odo->speed : sc.ego.speed;

    if (s_now >= sc.ego.goal) {
      m.reached_goal = true;
      m.time_to_goal_s = now;
      break;
    }
    if (tick == total_tracks) break;

    if (tick % tracks_per_plan == 0) {
      // observation → prediction
      for (size_t i = 0; i < sc.agents.size(); ++i) {
        const planner::Pose2 pose = world.AgentPose(static_cast<int>(i));
        beliefs[i].Update(observer.Observe(pose, 0.0, now));
      }
      // ST obstacles per agent and hypothesis, then joint futures (products)
      std::vector<std::vector<std::vector<planner::StObstacle>>> obs(sc.agents.size());
      for (size_t i = 0; i < sc.agents.size(); ++i) {
        for (int h = 0; h < static_cast<int>(beliefs[i].hypotheses().size()); ++h) {
          obs[i].push_back(planner::ObstaclesFromTrajectory(
              path, ego_fp, beliefs[i].Predict(h, now, horizon), agent_fp[i], opt.planning_margin_m,
              sc.agents[i].name));
        }
      }
      planner::PlanningProblem problem;
      problem.horizon = horizon;
      problem.ego = {s_now, std::max(0.0, v_meas),
                     std::clamp(planned_a_next, sc.ego.limits.a_min, sc.ego.limits.a_max)};
      problem.limits = sc.ego.limits;
      problem.weights = sc.ego.weights;
      problem.planner = opt.planner;
      problem.decision.mode = planner::DecisionConfig::Mode::kSearch;
      problem.decision.reveal_time = planner::JointRevealTime(beliefs, now, horizon);
      for (const planner::JointFuture& jf : planner::JointFutures(beliefs)) {
        planner::Future f{jf.name, jf.probability, {}};
        for (size_t i = 0; i < sc.agents.size(); ++i) {
          const auto& o = obs[i][jf.hypotheses[i]];
          f.obstacles.insert(f.obstacles.end(), o.begin(), o.end());
        }
        problem.futures.push_back(std::move(f));
      }
      // probabilities are products of posteriors: renormalise against rounding
      double total = 0.0;
      for (const planner::Future& f : problem.futures) total += f.probability;
      for (planner::Future& f : problem.futures) f.probability /= total;

      const planner::Plan plan = speed_planner.MakePlan(problem);
      plan_ms.push_back(plan.stats.solve_ms);
      ++m.cycles;
      m.fallbacks += plan.status == planner::PlanStatus::kFallback;
      m.emergencies += plan.status == planner::PlanStatus::kEmergency;
      if (opt.planner == planner::PlannerKind::kMulti && problem.futures.size() > 1 &&
          plan.status == planner::PlanStatus::kOk) {
        m.min_decision_time_s = std::min(m.min_decision_time_s, plan.decision_step * horizon.dt);
      }
      // follow the trunk, then the branch of the most probable future
      const planner::PlanBranch* follow = &plan.branches.front();
      for (const planner::PlanBranch& b : plan.branches) {
        if (b.probability > follow->probability) follow = &b;
      }
      speed_plan.stamp = now;
      speed_plan.v = follow->trajectory.v;
      planned_a_next = follow->trajectory.a[1];
      if (opt.on_plan) opt.on_plan(planner::PlanToJson(plan), now);
      speeds_10hz.push_back(ego.speed);
    }

    // tracking → bridge → (emulated) VESC
    const planner::TrackingCommand cmd = tracker.Command(ego.pose, v_meas, speed_plan, now);
    actuators.Send({cmd.speed, cmd.steering});
    for (int k = 0; k < steps_per_track; ++k) {
      vesc.Apply(world.time());
      const StepReport rep = world.Step(1);
      for (size_t i = 0; i < rep.min_clearance.size(); ++i) {
        m.min_clearance_m = std::min(m.min_clearance_m, rep.min_clearance[i]);
        if (rep.first_contact[i]) {
          m.collided = true;
          if (!m.first_collision_s || *rep.first_contact[i] < *m.first_collision_s) {
            m.first_collision_s = *rep.first_contact[i];
          }
        }
      }
    }
    vesc.Publish(world.time());
    m.min_speed_mps = std::min(m.min_speed_mps, world.Ego().speed);
    if (opt.on_tick) opt.on_tick(world, world.time());
    if (opt.realtime) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(world.time())));
    }
  }

  m.progress_m = s_now - s_start;
  m.sim_time_s = world.time();
  if (!std::isfinite(m.min_speed_mps)) m.min_speed_mps = 0.0;
  if (!std::isfinite(m.min_decision_time_s)) m.min_decision_time_s = horizon.steps * horizon.dt;
  for (size_t k = 1; k < speeds_10hz.size(); ++k) {
    m.max_decel_mps2 =
        std::max(m.max_decel_mps2, (speeds_10hz[k - 1] - speeds_10hz[k]) * opt.plan_rate_hz);
  }
  double jerk2 = 0.0;
  int nj = 0;
  for (size_t k = 2; k < speeds_10hz.size(); ++k) {
    const double j = (speeds_10hz[k] - 2 * speeds_10hz[k - 1] + speeds_10hz[k - 2]) *
                     opt.plan_rate_hz * opt.plan_rate_hz;
    jerk2 += j * j;
    ++nj;
  }
  m.rms_jerk_mps3 = nj > 0 ? std::sqrt(jerk2 / nj) : 0.0;
  m.plan_ms = Summarize(plan_ms);
  m.solver = speed_planner.options().solver.empty() ? planner::QpSolverNames().front()
                                                    : speed_planner.options().solver;
  m.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return m;
}

}  // namespace ddp::twin
