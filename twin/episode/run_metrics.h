#pragma once

/// @file
/// What one episode produced (FORMATS.md §4): safety, progress, comfort and timing.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "twin/sense/input_counters.h"

namespace ddp::twin {

struct TimingSummary {
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

struct RunMetrics {
  std::string scenario;
  std::string planner;
  std::map<std::string, std::string> truth;
  bool collided = false;
  std::optional<double> first_collision_s;
  double min_clearance_m = 0.0;  ///< smallest ego–agent footprint distance (0 when touching)
  bool reached_goal = false;
  std::optional<double> time_to_goal_s;
  double progress_m = 0.0;      ///< arc length covered along the ego path
  double min_speed_mps = 0.0;   ///< lowest speed before the goal
  double max_decel_mps2 = 0.0;  ///< largest deceleration (10 Hz speed differences)
  double rms_jerk_mps3 = 0.0;   ///< RMS of the second difference of speed at 10 Hz
  TimingSummary plan_ms;        ///< wall time per planning cycle
  int cycles = 0;
  int fallbacks = 0;
  int emergencies = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  // additive fields
  std::string solver;
  std::optional<std::uint64_t> seed;
  /// Smallest t_d (s) the delayed-decision planner locked while the futures were still to be
  /// told apart: over `multi`'s ok cycles that planned two or more futures (after the
  /// probability floor) with the reveal still ahead (reveal step > 0). The horizon when no
  /// cycle was such (another planner, a certain scene, or the reveal never ahead).
  double min_decision_time_s = 0.0;
  std::string bridge = "memory";         ///< the --bridge the frames went through
  std::string estimate;                  ///< how the ego was estimated (localisation + odometry)
  std::optional<std::string> link_lost;  ///< why the link to the car was lost, if it was
  /// Largest deceleration (m/s², 10 Hz speed differences like max_decel_mps2) over the
  /// intervals that end before the first contact: the braking, apart from the impact.
  double max_brake_decel_mps2 = 0.0;
  /// The safety margin (m) the planner kept around each agent (scenario, default or --margin).
  std::map<std::string, double> margins_m;
  /// Whether a contact was the ego's fault: one while the ego moved that no agent made by
  /// running into it from behind (twin/episode/collision_geometry.h, ClassifyContact).
  bool at_fault_collided = false;
  std::optional<double> first_at_fault_collision_s;  ///< when the first such contact began
  int at_fault_collisions = 0;  ///< agents the ego touched at fault, each counted once
  /// Smallest time-to-collision (s) over the tracking ticks: the ego and each agent held at
  /// their velocities, the earliest overlap within kTimeToCollisionHorizonS (0 while they
  /// touch); nothing when no tick's extrapolation overlapped.
  std::optional<double> min_time_to_collision_s;
  /// Set when the controller itself stopped the car and so ended the run (a FW 5.03+ VESC's
  /// status byte): "command timeout" or "kill switch"; link_lost says more. In the JSON only
  /// when set.
  std::optional<std::string> controller_stop;
  /// GET_VALUES replies that carried a fault code, by bridge::VescFaultText ("fault code 5").
  /// In the JSON only when one did.
  std::map<std::string, std::uint64_t> vesc_faults;
  /// The outside inputs of the run (--localisation, --agents udp:), keyed "localisation" and
  /// "agents": each one's source and datagram counts. In the JSON only when one was given.
  std::map<std::string, ExternalInputReport> external_inputs;
};

/// The JSON object of FORMATS.md §4 (null for absent optionals), plus additive fields.
nlohmann::json ToJson(const RunMetrics& m);

/// Median, 95th percentile and maximum of samples (zeros when empty).
TimingSummary Summarize(std::vector<double> samples);

}  // namespace ddp::twin
