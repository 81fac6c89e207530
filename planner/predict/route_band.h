#pragma once

/// @file
/// Uncertainty as geometry (README "Prediction that follows the observation"): where an agent
/// may be at each step of the horizon, as an interval of arc length along a route — between a
/// slow and a fast bound that grow with the prediction horizon — and a lateral widening of
/// its footprint. planner/predict/st_geometry sweeps the footprint over each interval
/// (ObstaclesFromBand).
///
/// Under a hypothesis (HypothesisBand), from its RouteAnchor, Δ after the anchor:
///   s_lo(Δ) = s + S(φ + r_lo·Δ) − S(φ) − n·σ_s,   s_hi(Δ) = s + S(φ + r_hi·Δ) − S(φ) + n·σ_s,
///   r_lo = max(0, (r − n·σ_r)·(1 − e)),          r_hi = (r + n·σ_r)·(1 + e),
/// with σ_s the tracker's σ along the route, σ_r the rate's σ, n = `sigmas` and e =
/// `rate_error` (what the script's shape gets wrong beyond its pace). Both bounds follow the
/// script's shape: a pause ends between φ's end reached at r_hi and at r_lo, so a late, early,
/// slow or fast agent is inside the band once its rate is measured.
///
/// The catch-all (CatchAllBand), for an agent that fits no hypothesis: its tracked motion
/// held, straight at constant velocity along the tracked velocity (or the observed heading
/// when it stands), with along and lateral spreads n·σ(Δ) (σ² = σ²_pos + σ²_vel·Δ², the
/// tracker's, per direction) + ½·a·Δ² (a = `catch_all_accel`: the speed or direction change it
/// may make unannounced), and e·v·Δ along.

#include <optional>
#include <vector>

#include "planner/core/limits.h"
#include "planner/geometry/path.h"
#include "planner/geometry/phase_profile.h"
#include "planner/geometry/timed_pose.h"
#include "planner/predict/agent_tracker.h"
#include "planner/predict/route_anchor.h"

namespace ddp::planner {

/// The bands' sizes; Validate checks them.
struct BandParams {
  /// n: how many σ of the tracker's position and of the rate each bound holds.
  double sigmas = 2.0;
  /// e: relative model error of the pace on both bounds.
  double rate_error = 0.1;
  /// a (m/s²): the catch-all's unannounced acceleration, along and across.
  double catch_all_accel = 0.3;
};

/// Throws std::invalid_argument naming the field ("prediction band.<field>"): values must be
/// finite, sigmas > 0, rate_error in [0, 1), catch_all_accel ≥ 0.
void Validate(const BandParams& params);

/// The agent at time t is somewhere on the route between arc lengths s_lo and s_hi, its
/// footprint (oriented along the route) widened by `lateral` on both sides.
struct RouteBandSample {
  double t = 0.0;  ///< relative to the prediction's "now"
  double s_lo = 0.0;
  double s_hi = 0.0;
  double lateral = 0.0;
};

/// A route and the band along it, one sample per horizon step.
struct RouteBand {
  Path route;
  std::vector<RouteBandSample> samples;
};

/// The band of one hypothesis from `anchor`, at now + k·dt, k = 0..N (now ≥ anchor.t), capped
/// at the route's end. Throws std::invalid_argument for a bad horizon or now < anchor.t.
RouteBand HypothesisBand(const PhaseProfile& profile, const RouteAnchor& anchor, double now,
                         const Horizon& horizon, const BandParams& params);

/// The catch-all's band from `tracked` (its speed below min_speed: it stands, facing
/// `heading` if observed, else +x). Same errors as HypothesisBand.
RouteBand CatchAllBand(const TrackState& tracked, std::optional<double> heading, double min_speed,
                       double now, const Horizon& horizon, const BandParams& params);

/// The middle of a band: the pose at (s_lo + s_hi)/2 for the catch-all, and for a hypothesis
/// its rate's own prediction (HypothesisTrajectory) — what reveal times and drawings use.
std::vector<TimedPose> CatchAllTrajectory(const TrackState& tracked, std::optional<double> heading,
                                          double min_speed, double now, const Horizon& horizon);

/// The hypothesis's prediction at its estimated rate: the pose at ArcAfter(anchor, Δ, r).
std::vector<TimedPose> HypothesisTrajectory(const PhaseProfile& profile, const RouteAnchor& anchor,
                                            double now, const Horizon& horizon);

}  // namespace ddp::planner
