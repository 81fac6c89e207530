#pragma once

/// @file
/// Where a hypothesis says the agent is, re-anchored on the tracker at every observation
/// (README "Prediction that follows the observation"). The anchor is the tracked position's
/// projection onto the hypothesis's route (arc length s), the script's phase φ there (a
/// PhaseProfile: the script time at which it puts the agent at s; during a scripted pause, the
/// previous phase advanced by the elapsed time, so the pause lasts its scripted time from
/// when the agent really got there) and the rate r at which the agent plays its script
/// (1: as scripted; 0.7: 30 % slower, pauses 1/0.7 as long).
///
/// The observed speed blends into the profile through r: while both the script and the agent
/// move (speed ≥ min_speed), each observation measures r_obs = v_along / v_script(φ) (the
/// tracked velocity along the route's tangent over the script's speed at the phase), with
/// variance (σ²_v,along + speed_error²) / v_script², and a scalar Kalman filter on r (a random
/// walk of `noise` per √s) blends it in. While the agent or the script stands, r is not
/// measured (a wait is no evidence of a slower agent) and only its variance grows. Forward
/// from the anchor the hypothesis predicts s(t) = s + S(φ + r·Δt) − S(φ).

#include <optional>

#include "planner/geometry/phase_profile.h"
#include "planner/predict/agent_tracker.h"

namespace ddp::planner {

/// The rate filter's tuning; Validate checks it.
struct RateParams {
  /// σ of r before anything is measured (around 1: the script as written).
  double initial_sigma = 0.3;
  /// Random walk of r (1/√s): how fast an agent may change its pace.
  double noise = 0.1;
  /// What the script's speed gets wrong at one instant (m/s), beside the tracker's σ.
  double speed_error = 0.1;
  /// Below this speed (m/s) the agent or the script stands: r is not measured.
  double min_speed = 0.1;
  /// r stays within [0, max].
  double max = 3.0;
  /// The phase is clamped into the phases the script gives anywhere within this many σ of
  /// the tracked arc length (PhaseWindow): position noise at a pause neither restarts it
  /// (the arc jitters back) nor skips it (forward).
  double phase_sigmas = 3.0;
};

/// Throws std::invalid_argument naming the field ("prediction rate.<field>"): every value
/// must be finite and > 0.
void Validate(const RateParams& params);

/// The phases at which the script puts the agent anywhere in [s − n·sd, s + n·sd], n =
/// phase_sigmas.
PhaseInterval PhaseWindow(const PhaseProfile& profile, double s, double sd,
                          const RateParams& params);

/// One hypothesis's anchor on its route at the time of the last observation.
struct RouteAnchor {
  double t = 0.0;          ///< observation time (s)
  double s = 0.0;          ///< the tracked position's arc length on the route
  double phase = 0.0;      ///< φ: the script's time at that point of the script
  double rate = 1.0;       ///< r: script seconds per second
  double rate_var = 0.0;   ///< variance of r
  double along_var = 0.0;  ///< variance of the tracked position along the route (m²)
};

/// The anchor at `tracked` (its time, position and velocity). Without a previous anchor the
/// phase guess is the run time (the script's own clock), r = 1 with σ initial_sigma; with
/// one, the previous phase advanced by r·Δt. Either guess is clamped into PhaseWindow at s
/// with the tracker's σ along the route.
RouteAnchor Reanchor(const PhaseProfile& profile, const std::optional<RouteAnchor>& previous,
                     const TrackState& tracked, const RateParams& params);

/// Arc length dt after the anchor when the agent plays its script at `rate`:
/// s + S(φ + rate·dt) − S(φ); once the script has ended (φ + rate·dt ≥ final_phase), where it
/// ends (or s, if the agent is already beyond).
double ArcAfter(const PhaseProfile& profile, const RouteAnchor& anchor, double dt, double rate);

}  // namespace ddp::planner
