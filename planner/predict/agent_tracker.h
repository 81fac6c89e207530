#pragma once

/// @file
/// A tracker per agent (README "Prediction that follows the observation"): a constant-velocity
/// Kalman filter on the observed positions, so every prediction starts from a filtered
/// position and velocity with their covariance rather than from one noisy position.
///
/// State x = (px, py, vx, vy) in the map frame. Motion: x' = F x with F the constant-velocity
/// transition over Δt, driven by white acceleration of spectral density q = σ_a² per axis
/// (σ_a = `acceleration_noise`), so Q = q·[[Δt³/3, Δt²/2], [Δt²/2, Δt]] per axis (the standard
/// continuous white-noise-acceleration model). Observation: z = (px, py) + v, v ~ N(0, R),
/// R = (observation_noise² + position_floor²)·I: the noise the scenario states for its sensor,
/// plus a floor so a noise-free twin still has an invertible innovation. The first
/// observation sets the position (covariance R) and zero velocity with σ =
/// `initial_speed_sigma` per axis.

#include <Eigen/Dense>

namespace ddp::planner {

/// The tracker's tuning; Validate checks it.
struct TrackerParams {
  /// σ_a (m/s² per √Hz): how fast an agent may change its velocity unannounced.
  double acceleration_noise = 1.0;
  /// Floor added to the sensor's position noise (m), for a noise-free twin.
  double position_floor = 0.01;
  /// σ of each velocity component before anything is known (m/s).
  double initial_speed_sigma = 1.5;
};

/// Throws std::invalid_argument naming the field ("prediction tracker.<field>") for a value
/// that is not finite or not > 0.
void Validate(const TrackerParams& params);

/// Filtered state at time t.
struct TrackState {
  double t = 0.0;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< px, py, vx, vy
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();  ///< covariance of x

  Eigen::Vector2d position() const { return x.head<2>(); }
  Eigen::Vector2d velocity() const { return x.tail<2>(); }
  Eigen::Matrix2d position_cov() const { return P.topLeftCorner<2, 2>(); }
  Eigen::Matrix2d velocity_cov() const { return P.bottomRightCorner<2, 2>(); }
};

/// The constant-velocity Kalman filter of one agent.
class AgentTracker final {
 public:
  /// `observation_noise` (m, ≥ 0): the sensor's σ per coordinate. Throws as Validate does,
  /// and for a negative or non-finite observation_noise.
  AgentTracker(TrackerParams params, double observation_noise);

  /// The state predicted to time t ≥ the last update (the KF prior); throws
  /// std::runtime_error before the first Update.
  TrackState PredictTo(double t) const;
  /// Innovation covariance H P⁻ Hᵀ + R of an observation at t (for gates and likelihoods).
  Eigen::Matrix2d InnovationCov(double t) const;
  /// Filters the position observed at t (the first call initialises the track). Throws
  /// std::invalid_argument for a non-finite position or an observation older than the last.
  void Update(double t, const Eigen::Vector2d& z);

  bool initialised() const { return initialised_; }
  /// The filtered state after the last Update.
  const TrackState& state() const { return state_; }
  /// R: the observation noise covariance (isotropic).
  double observation_variance() const { return r_; }

 private:
  TrackerParams params_;
  double r_ = 0.0;
  bool initialised_ = false;
  TrackState state_;
};

}  // namespace ddp::planner
