#pragma once

/// @file
/// One closed-loop episode (README "One tick of the loop"): MuJoCo physics at the
/// model's timestep; at 10 Hz observation → prediction → ST obstacles → plan; at 50 Hz
/// pure-pursuit and speed tracking → DriveCommand → bridge → VESC emulation → actuators.
/// All in simulated time, lock-step and deterministic; the planner sees only observations.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "bridge/transport/transport_tap.h"
#include "planner/core/planning_problem.h"
#include "planner/stack/autonomy_stack.h"
#include "planner/stack/stack_rates.h"
#include "twin/car/car_link.h"
#include "twin/episode/run_metrics.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/truth_deviation.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// How an episode runs: the planner and its backend, the loop's rates, and hooks to observe it.
struct EpisodeOptions {
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
  std::string solver;                 ///< QP backend; empty: the default
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed (observation noise)
  /// Pace simulated time by the wall clock. A serial bridge (the real car) always is: its
  /// controller's deadlines are real seconds, and it must not get a run's frames in a burst.
  bool realtime = false;
  /// Which link carries the VESC frames (--bridge): memory (default), pty, serial:DEVICE.
  BridgeSpec bridge;
  /// The emulated controller (memory and pty): command timeout, actuation latency, ...
  VescEmulatorOptions vesc;
  /// Feed the stack the physics' pose every tick (overrides the scenario's localisation).
  bool perfect_localisation = false;
  /// Every agent plays its truth deviated (later, sooner, slower, faster than scripted); the
  /// planner's hypotheses stay as written (twin report's robustness section).
  TruthDeviation truth_deviation;
  /// The loop's clocks in simulated time (the stack's own: planning cycles and tracking
  /// ticks per simulated second, the horizon).
  planner::StackRates rates;
  /// Called after every planning cycle with the plan JSON (FORMATS.md §2) and sim time.
  std::function<void(const nlohmann::json& plan, double t)> on_plan;
  /// Called after every tracking tick (50 Hz), once that tick's physics steps are done, with
  /// the world and its sim time: the seam for an off-screen renderer or recorder. A run makes
  /// sim_time_s · rates.track_rate_hz calls, the last at sim_time_s; none for the state at t = 0.
  /// It runs inside the loop (before realtime pacing); the reference is valid during the call.
  std::function<void(const World& world, double t)> on_tick;
  /// Someone draws the run (a clip, a sheet, frames: ClipSession::Attach sets it): the world
  /// gets the agents' visual bodies. Never changes the physics (WorldOptions::visual_bodies).
  bool drawn = false;
  /// Called after every tracking tick's stack update (before that tick's physics steps),
  /// with the stack: its watch() has the problem, the ST obstacles per hypothesis, the plan
  /// and the command; beliefs() and config() the agents' hypotheses and posteriors. The seam
  /// for renderers and loggers that need the typed plan. Read-only: a run with it gives the
  /// same bits as one without.
  std::function<void(const planner::AutonomyStack& stack, double t)> on_stack;
  /// Called once at t = 0 before the first physics step and after every physics step, with
  /// the world and its time: frames at exact times (physics-step resolution). Read-only.
  std::function<void(const World& world, double t)> on_step;
  /// Called just before every stack.Tick with the input the stack gets and its time: what
  /// `--record` keeps (twin/record). Read-only: a run with it gives the same bits.
  std::function<void(const planner::TickInput& input, double now)> on_input;
  /// Called with the bytes of every write to the controller (kOut) and every read from it
  /// (kIn), handshake included, and the sim time: the VESC frames `--record` keeps. Read-only.
  std::function<void(bridge::TransportTap::Direction direction, std::span<const std::uint8_t> bytes,
                     double t)>
      on_frame;
  /// Asked once per tracking tick, before the car's half: a reason ends the run as a lost link
  /// does (the link writes SET_CURRENT_BRAKE, the metrics' link_lost is the reason). `twin
  /// run` answers it from its StopSignals (twin/episode/stop_signals.h).
  std::function<std::optional<std::string>()> stop;
  /// Called every tracking tick just before stack.Tick, after the twin's own inputs are
  /// filled in, with the tick's time and its input to change: localisation and traffic from
  /// outside (twin/sense/external_feed.h) replace the twin's fix and agents' observations here.
  std::function<void(double now, planner::TickInput& in)> amend_input;
};

/// Runs the scenario with its agents following their truth. Throws InputError for bad
/// options, BridgeSetupError when the link cannot be set up, ModelLoadError / PhysicsWarning
/// from the world (a run that goes unstable ends with a clear message instead of producing
/// nonsense). A link lost during the run, or options.stop, ends it early: the metrics'
/// link_lost says why.
RunMetrics RunEpisode(const Scenario& scenario, const std::filesystem::path& models_dir,
                      const EpisodeOptions& options);

}  // namespace ddp::twin
