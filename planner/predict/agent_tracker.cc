#include "planner/predict/agent_tracker.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/core/finite.h"

namespace ddp::planner {

namespace {

void RequirePositive(double value, const char* field) {
  const std::string name = std::string("prediction tracker.") + field;
  RequireFinite(value, name);
  if (!(value > 0.0)) throw std::invalid_argument(name + " must be > 0");
}

}  // namespace

void Validate(const TrackerParams& p) {
  RequirePositive(p.acceleration_noise, "acceleration_noise");
  RequirePositive(p.position_floor, "position_floor");
  RequirePositive(p.initial_speed_sigma, "initial_speed_sigma");
}

AgentTracker::AgentTracker(TrackerParams params, double observation_noise) : params_(params) {
  Validate(params_);
  RequireFinite(observation_noise, "prediction observation_noise");
  if (observation_noise < 0.0) {
    throw std::invalid_argument("prediction observation_noise must be >= 0");
  }
  r_ = observation_noise * observation_noise + params_.position_floor * params_.position_floor;
}

TrackState AgentTracker::PredictTo(double t) const {
  if (!initialised_) throw std::runtime_error("tracker: no observation yet");
  const double dt = t - state_.t;
  if (!(dt >= 0.0)) throw std::invalid_argument("tracker: prediction before the last update");
  TrackState out = state_;
  out.t = t;
  if (dt == 0.0) return out;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = params_.acceleration_noise * params_.acceleration_noise;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q * dt * dt * dt / 3.0;
    Q(axis, axis + 2) = Q(axis + 2, axis) = q * dt * dt / 2.0;
    Q(axis + 2, axis + 2) = q * dt;
  }
  out.x = F * state_.x;
  out.P = F * state_.P * F.transpose() + Q;
  return out;
}

Eigen::Matrix2d AgentTracker::InnovationCov(double t) const {
  return PredictTo(t).position_cov() + r_ * Eigen::Matrix2d::Identity();
}

void AgentTracker::Update(double t, const Eigen::Vector2d& z) {
  RequireFinite(t, "tracker observation t");
  RequireFinite(z.x(), "tracker observation x");
  RequireFinite(z.y(), "tracker observation y");
  if (!initialised_) {
    state_.t = t;
    state_.x << z, 0.0, 0.0;
    const double v0 = params_.initial_speed_sigma * params_.initial_speed_sigma;
    state_.P = Eigen::Vector4d(r_, r_, v0, v0).asDiagonal();
    initialised_ = true;
    return;
  }
  if (t < state_.t) throw std::invalid_argument("tracker: observation older than the last");
  const TrackState prior = PredictTo(t);
  const Eigen::Matrix2d S = prior.position_cov() + r_ * Eigen::Matrix2d::Identity();
  // K = P Hᵀ S⁻¹ with H = [I 0]; S is 2×2 and positive definite (R > 0)
  const Eigen::Matrix<double, 4, 2> K = prior.P.leftCols<2>() * S.inverse();
  state_.t = t;
  state_.x = prior.x + K * (z - prior.position());
  // Joseph form: stays symmetric and positive semi-definite under rounding
  Eigen::Matrix<double, 4, 4> IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  state_.P = IKH * prior.P * IKH.transpose() + r_ * K * K.transpose();
}

}  // namespace ddp::planner
