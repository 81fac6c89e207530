#pragma once

/// @file
/// Whether an agent still fits any of its hypotheses (README "Prediction that follows the
/// observation"): a χ² gate on the tracker against each hypothesis's route, with hysteresis.
///
/// The statistic of one route, for the tracked state (position p, velocity v, covariance P):
///   g = dᵀ (P_pos + σ²_lat·I)⁻¹ d  +  (n·v)² / (nᵀ P_vel n + σ²_v + (σ_h·|v|)²),
/// d the offset from the route's closest point (beyond its ends too), n the route's normal
/// there: "how many σ off the route, and how fast across it". σ_lat (`lateral_error`), σ_v
/// (`speed_error`) and σ_h (`heading_error`) are what the route itself gets wrong — a route
/// is a lane's centre line, agents wander in it and cut corners, and the tracker's velocity
/// lags a turn. With ~2 degrees of freedom, g > 13.8 has 0.1 % probability when the route is
/// right (`enter`); g < 9.21 (1 %) is a fit again (`exit`). The catch-all takes over after
/// `cycles` consecutive observations with every route's g above `enter`, and hands back after
/// `cycles` consecutive ones with some route's g below `exit`.

#include <vector>

#include "planner/geometry/path.h"
#include "planner/predict/agent_tracker.h"

namespace ddp::planner {

/// The gate's tuning; Validate checks it.
struct GateParams {
  double enter = 13.8;          ///< χ² above which no route fits (99.9 %, 2 d.o.f.)
  double exit = 9.21;           ///< χ² below which a route fits again (99 %); ≤ enter
  int cycles = 3;               ///< consecutive observations to take over / hand back
  double lateral_error = 0.15;  ///< m
  double speed_error = 0.2;     ///< m/s
  double heading_error = 0.2;   ///< rad
};

/// Throws std::invalid_argument naming the field ("prediction gate.<field>"): non-finite
/// values, enter or exit ≤ 0 (a gate of 0 rejects every route), exit > enter, cycles < 1, a
/// negative error.
void Validate(const GateParams& params);

/// The statistic g of `tracked` against `route` (see the file comment).
double RouteFitStatistic(const Path& route, const TrackState& tracked, const GateParams& params);

/// The hysteresis: whether the catch-all is in force.
class FitGate final {
 public:
  explicit FitGate(GateParams params);

  /// One observation's statistics, one per hypothesis; returns whether the catch-all is in
  /// force after it.
  bool Step(const std::vector<double>& statistics);
  bool catch_all() const { return catch_all_; }
  const GateParams& params() const { return params_; }

 private:
  GateParams params_;
  bool catch_all_ = false;
  int run_ = 0;  // consecutive observations pointing the other way
};

}  // namespace ddp::planner
