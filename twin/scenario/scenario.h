#pragma once

/// @file
/// A scenario (FORMATS.md §3): the scene, the ego's task, the agents with their possible
/// futures and the truth, plus the project's optional `expectations`, `observation_noise` and
/// `seed` (models/scenarios/README.md). Parsed and validated once into types that cannot be
/// invalid; every error names the file and the field.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/limits.h"
#include "planner/geometry/agent_motion.h"
#include "planner/geometry/path.h"
#include "planner/geometry/speed_profile.h"
#include "planner/predict/prediction.h"
#include "twin/world/agent_body.h"
#include "twin/scenario/localisation_settings.h"

namespace ddp::twin {

/// One possible behaviour of an agent: a route from the agent's start at a speed profile.
struct AgentFuture {
  std::string name;
  double probability = 1.0;  ///< in [0, 1]; an agent's futures sum to 1
  planner::Path path;        ///< at least two points, starting at the agent's start
  planner::SpeedProfile speed;
  /// The motion this future describes (the twin's script when it is the truth).
  planner::AgentMotion Motion() const { return planner::AgentMotion(path, speed); }
};

/// A traffic agent.
struct ScenarioAgent {
  std::string name;  ///< unique within the scenario
  AgentKind kind = AgentKind::kPedestrian;
  double length = 0.0;               ///< m, > 0
  double width = 0.0;                ///< m, > 0
  std::vector<AgentFuture> futures;  ///< at least one; the same start point
  int truth = 0;                     ///< index into futures of what the agent really does
  /// Safety margin (m, ≥ 0) the planner keeps around this agent's footprint: the scenario's
  /// `margin`, else DefaultMargin(kind); `twin run/sweep --margin` overrides it.
  double margin = 0.0;
  /// Its physical body in the twin.
  AgentBody Body() const { return {name, kind, length, width}; }
  /// The future it really follows.
  const AgentFuture& Truth() const { return futures[truth]; }
  /// Index of the future with this name, or -1.
  int FutureIndex(const std::string& future) const;
};

/// The ego's task.
struct EgoTask {
  planner::Path path;        ///< reference path in world x, y
  double speed = 0.0;        ///< initial speed (m/s), ≥ 0
  double goal = 0.0;         ///< arc length along the path that ends the run successfully, > 0
  planner::Limits limits;    ///< v_max > 0, a_min < 0 < a_max, j_min < 0 < j_max
  planner::Weights weights;  ///< defaults of planner::Weights where not given
};

/// Standard deviations of the noise on what the twin observes of agents (0: exact).
struct ObservationNoise {
  double position = 0.0;  ///< m, per coordinate
  double heading = 0.0;   ///< rad
};

/// A run's minimum speed at or below this (m/s) counts as having stopped (`stopped`).
inline constexpr double kStoppedSpeedMps = 0.05;

/// "This run reaches the goal at most `at_most_ratio` times as late as `planner` does on the
/// same truth and seed" (a relative expectation: the sweep must hold that other run).
struct TimeToGoalVs {
  std::string planner;         ///< multi, most_likely or conservative
  double at_most_ratio = 1.0;  ///< > 0
};

/// The deviations a robustness expectation's runs are made under (models/scenarios/README.md,
/// "Robustness expectations"); each optional, none given: the scenario as written. The
/// perturbations of `twin report`, combined.
struct RunPerturbation {
  std::optional<double> latency_s;    ///< the emulated VESC's actuation latency (s, [0, 1])
  std::optional<double> speed_scale;  ///< every agent's true script this many times as fast
  std::optional<double> shift_s;      ///< every agent's true script this much later (< 0: sooner)
  std::optional<double> noise_scale;  ///< observation noise × this (≥ 0)
  /// Whether any deviation is given.
  bool Any() const { return latency_s || speed_scale || shift_s || noise_scale; }
  /// "latency 0.1 s, speed x1.3, shift -0.5 s, noise x2" (the given ones), "none".
  std::string Describe() const;
  bool operator==(const RunPerturbation&) const = default;
};

/// What a run of this scenario should produce, for `twin sweep`.
struct Expectation {
  /// The planner it applies to (multi, most_likely, conservative); nullopt: any planner.
  std::optional<std::string> planner;
  /// The truth it applies to (agent → future; agents not named match anything); nullopt: any.
  std::optional<std::map<std::string, std::string>> truth;
  /// The runs it applies to are made under this (none: the scenario as written); `twin
  /// sweep` runs them beside the unperturbed ones.
  RunPerturbation perturbation;
  std::optional<bool> collided;              ///< the run's `collided` must equal this
  std::optional<bool> at_fault_collided;     ///< the run's `at_fault_collided` must equal this
  /// The run's min_time_to_collision_s must be ≥ this (none within the horizon holds).
  std::optional<double> min_time_to_collision_s;
  std::optional<bool> reached_goal;          ///< the run's `reached_goal` must equal this
  std::optional<double> min_clearance_m;     ///< the run's min_clearance_m must be ≥ this
  std::optional<double> max_time_to_goal_s;  ///< the run must reach the goal within this
  std::optional<double> min_speed_at_least_mps;  ///< min_speed_mps ≥ this: slowed, never stopped
  /// true: min_speed_mps ≤ kStoppedSpeedMps (the car came to rest); false: it never did.
  std::optional<bool> stopped;
  std::optional<double> max_brake_decel_at_most_mps2;   ///< max_brake_decel_mps2 ≤ this
  std::optional<double> max_brake_decel_at_least_mps2;  ///< max_brake_decel_mps2 ≥ this
  std::optional<TimeToGoalVs> time_to_goal_vs;          ///< relative to another planner's run
  /// At least one of these (checks only, no planner or truth of their own) must hold, e.g.
  /// "collides or brakes at its limit".
  std::vector<Expectation> any_of;
  /// Whether it applies to a run with this planner and truth (agent → future).
  bool AppliesTo(const std::string& run_planner,
                 const std::map<std::string, std::string>& run_truth) const;
};

/// A validated scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::string scene;                 ///< scene name
  std::filesystem::path scene_file;  ///< models/scenes/<scene>.xml (exists)
  double duration = 0.0;             ///< s of simulated time, > 0
  EgoTask ego;
  std::vector<ScenarioAgent> agents;
  ObservationNoise observation_noise;
  LocalisationSettings localisation;  ///< how the ego is localised (default: noisy, 10 Hz)
  std::optional<std::uint64_t> seed;  ///< for observation noise
  std::vector<Expectation> expectations;
  std::filesystem::path source;  ///< the file it came from ("" if parsed from text)
  /// The stack's prediction parameters: the defaults, or the `prediction` block's
  /// (twin/scenario/prediction_settings.h); observation_noise is the scenario's own.
  planner::PredictionParams prediction = {};

  /// The truth as agent → future name.
  std::map<std::string, std::string> TruthMap() const;
  /// The agents' bodies, in order.
  std::vector<AgentBody> Bodies() const;
};

/// The margin (m) a 1/10-scale car with ~5 cm localisation error keeps around an agent of
/// this kind when the scenario gives none: 0.15 for a pedestrian, 0.10 for a car (the
/// reasoning is in models/scenarios/README.md, "Margins").
double DefaultMargin(AgentKind kind);

/// Sets every agent's margin to `margin` (the CLI's --margin, checked there); a precondition:
/// std::invalid_argument unless it is finite and ≥ 0.
void OverrideMargins(Scenario& scenario, double margin);

/// Reads and validates a scenario file; scenes are looked up in models_dir/scenes. Throws
/// InputError "file: field: problem".
Scenario LoadScenario(const std::filesystem::path& file, const std::filesystem::path& models_dir);

/// Validates scenario text; file_label names it in errors.
Scenario ParseScenario(const std::string& text, const std::string& file_label,
                       const std::filesystem::path& models_dir);

/// Makes agent follow future (the CLI's truth override); InputError naming the agent or future
/// if either does not exist.
void OverrideTruth(Scenario& scenario, const std::string& agent, const std::string& future);

}  // namespace ddp::twin
