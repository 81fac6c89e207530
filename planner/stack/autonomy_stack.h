#pragma once

/// @file
/// What runs on the car, one tracking tick at a time (README "One tick of the
/// loop"): the ego estimate from localisation and odometry; at the planning rate, belief
/// updates from the agents' observations, ST obstacles per hypothesis, joint futures and the
/// reveal time, and the delayed-decision plan; at every tick, pure pursuit along the path and
/// the plan's speed (trunk, then the most probable branch) as a bridge::DriveCommand.
///
/// The stack never reads the world: the twin and the real car feed it the same typed inputs,
/// and whoever owns the ActuatorBridge sends the command. What a logger or renderer needs
/// (the problem, its obstacles per hypothesis, the plan, the command) is readable after each
/// tick through watch().

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bridge/core/drive_command.h"
#include "planner/control/tracking_controller.h"
#include "planner/core/plan.h"
#include "planner/core/planning_problem.h"
#include "planner/decide/speed_planner.h"
#include "planner/geometry/footprint.h"
#include "planner/geometry/path.h"
#include "planner/predict/prediction.h"
#include "planner/predict/st_geometry.h"
#include "planner/stack/delay_compensation.h"
#include "planner/stack/ego_estimator.h"
#include "planner/stack/problem_assembly.h"
#include "planner/stack/stack_rates.h"

namespace ddp::planner {

/// An agent as the stack knows it before the run: its name, the hypotheses a prediction
/// module offers for it (with priors), its footprint around its observed pose, and the
/// safety margin (m) its ST obstacles keep around that footprint: what localisation and
/// perception errors and the agent's own freedom of motion need (per agent type, see
/// models/scenarios/README.md; 0.1 m unless the caller says otherwise).
struct AgentModel {
  std::string name;
  std::vector<Hypothesis> hypotheses;
  Footprint footprint;
  double margin = 0.1;
};

/// Everything fixed for a run.
struct StackConfig {
  explicit StackConfig(Path reference) : path(std::move(reference)) {}

  Path path;                ///< the ego's reference path (map frame)
  Footprint ego_footprint;  ///< around the rear axle
  std::vector<AgentModel> agents;
  Limits limits;
  Weights weights;
  PlannerKind planner = PlannerKind::kMulti;
  PlannerOptions planner_options;
  PredictionParams prediction;
  TrackingParams tracking;
  StackRates rates;   ///< planning and tracking rates, horizon
  EgoEstimate start;  ///< the ego's known start pose and speed
  /// Command to motion (s, finite, ≥ 0): the car's calibrated actuation latency
  /// (models/car.yaml calibration.actuation_latency_s). Each cycle plans from the state at
  /// now + latency (delay compensation) and tracking commands the plan's speed for the time
  /// the command will act.
  double actuation_latency = 0.0;
  /// Whether every plan must leave a fail-safe stop that avoids every hypothesis of every
  /// agent (planner/decide/failsafe.h).
  bool failsafe = true;
};

/// The inputs of one tick: what the car can know at `now`.
struct TickInput {
  double now = 0.0;                             ///< s, run time
  std::optional<LocalisationFix> localisation;  ///< a fix, when one arrived this tick
  std::optional<bridge::Odometry> odometry;     ///< the bridge's latest odometry, if new
  /// Per agent (StackConfig::agents order), its observation this tick, if any. The belief
  /// update happens at planning ticks; give observations at those (PlansThisTick()).
  std::vector<std::optional<AgentObservation>> observations;
};

/// What a watcher can read after a tick.
struct StackWatch {
  EgoEstimate ego;                ///< the estimate this tick used
  double ego_s = 0.0;             ///< its arc length on the path
  bool planned = false;           ///< whether this tick ran a planning cycle
  int cycles = 0;                 ///< planning cycles so far
  double plan_stamp = 0.0;        ///< run time of the current plan's step 0: now + latency
  /// The commands sent and not yet acting when the plan was made, oldest first (with the one
  /// in force before them): what the plan's start state has been rolled through.
  std::vector<SentCommand> in_flight;
  PlanningProblem problem;        ///< the current plan's problem
  HypothesisObstacles obstacles;  ///< its ST obstacles per agent and hypothesis
  Plan plan;                      ///< the current plan
  int followed_branch = 0;        ///< index into plan.branches that tracking follows
  bridge::DriveCommand command;   ///< this tick's command
};

class AutonomyStack final {
 public:
  /// Throws std::invalid_argument naming the field for a bad configuration (rates that do
  /// not divide, bad tracking or prediction parameters, an unknown QP backend).
  explicit AutonomyStack(StackConfig config);
  AutonomyStack(const AutonomyStack&) = delete;
  AutonomyStack& operator=(const AutonomyStack&) = delete;

  /// Whether the next Tick runs a planning cycle (so its caller gathers observations).
  bool PlansThisTick() const { return tick_ % ticks_per_plan_ == 0; }

  /// One tracking tick; returns the command to send.
  bridge::DriveCommand Tick(const TickInput& input);

  /// The state after the last Tick (valid until the next).
  const StackWatch& watch() const { return watch_; }
  const StackConfig& config() const { return config_; }
  const Horizon& horizon() const { return horizon_; }
  /// The QP backend in use.
  const std::string& solver() const { return planner_.options().solver; }
  const std::vector<AgentBelief>& beliefs() const { return beliefs_; }

 private:
  void PlanCycle(const TickInput& input);

  StackConfig config_;
  Horizon horizon_;
  int ticks_per_plan_ = 5;
  long tick_ = 0;
  EgoEstimator estimator_;
  std::vector<AgentBelief> beliefs_;
  std::vector<Footprint> agent_footprints_;
  std::vector<double> agent_margins_;
  SpeedPlanner planner_;
  TrackingController tracker_;
  SpeedPlan speed_plan_;
  Eigen::VectorXd planned_a_;  // the followed branch's accelerations (speed_plan_'s steps)
  CommandQueue sent_;
  StackWatch watch_;
};

}  // namespace ddp::planner
