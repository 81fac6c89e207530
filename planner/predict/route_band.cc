#include "planner/predict/route_band.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/core/finite.h"

namespace ddp::planner {

namespace {

void RequireValid(const Horizon& horizon, double now, double since) {
  if (!std::isfinite(horizon.dt) || horizon.dt <= 0.0) {
    throw std::invalid_argument("prediction horizon dt must be positive");
  }
  if (horizon.steps < 0) throw std::invalid_argument("prediction horizon steps must be >= 0");
  if (!(now >= since)) {
    throw std::invalid_argument("prediction now must not be before the observation time");
  }
}

// The catch-all's straight line: through the tracked position along its velocity (or heading).
struct Line {
  Eigen::Vector2d origin;
  Eigen::Vector2d dir;
  double speed;
};

Line CatchAllLine(const TrackState& tracked, std::optional<double> heading, double min_speed) {
  const Eigen::Vector2d v = tracked.velocity();
  const double speed = v.norm();
  if (speed >= min_speed) return {tracked.position(), v / speed, speed};
  const double h = heading.value_or(0.0);
  return {tracked.position(), Eigen::Vector2d(std::cos(h), std::sin(h)), 0.0};
}

}  // namespace

void Validate(const BandParams& p) {
  RequireFinite(p.sigmas, "prediction band.sigmas");
  RequireFinite(p.rate_error, "prediction band.rate_error");
  RequireFinite(p.catch_all_accel, "prediction band.catch_all_accel");
  if (!(p.sigmas > 0.0)) throw std::invalid_argument("prediction band.sigmas must be > 0");
  if (p.rate_error < 0.0 || p.rate_error >= 1.0) {
    throw std::invalid_argument("prediction band.rate_error must lie in [0, 1)");
  }
  if (p.catch_all_accel < 0.0) {
    throw std::invalid_argument("prediction band.catch_all_accel must be >= 0");
  }
}

RouteBand HypothesisBand(const PhaseProfile& profile, const RouteAnchor& anchor, double now,
                         const Horizon& horizon, const BandParams& params) {
  RequireValid(horizon, now, anchor.t);
  const double n = params.sigmas;
  const double sd_r = std::sqrt(std::max(0.0, anchor.rate_var));
  const double r_lo = std::max(0.0, (anchor.rate - n * sd_r) * (1.0 - params.rate_error));
  const double r_hi = (anchor.rate + n * sd_r) * (1.0 + params.rate_error);
  const double spread = n * std::sqrt(std::max(0.0, anchor.along_var));
  const double length = profile.motion().route().length();
  RouteBand band{profile.motion().route(), {}};
  band.samples.reserve(horizon.steps + 1);
  for (int k = 0; k <= horizon.steps; ++k) {
    const double t = k * horizon.dt;
    const double since = now - anchor.t + t;
    // the anchor's s and its phase's S(φ) differ within PhaseWindow: each bound holds both
    // where the track puts the agent and the place the script does
    const double lo = std::min(ArcAfter(profile, anchor, since, r_lo),
                               profile.ArcAt(anchor.phase + r_lo * since)) -
                      spread;
    const double hi = std::max(ArcAfter(profile, anchor, since, r_hi),
                               profile.ArcAt(anchor.phase + r_hi * since)) +
                      spread;
    // the script ends at the route's end: the agent stops there (AgentMotion)
    band.samples.push_back({t, std::clamp(lo, 0.0, length), std::clamp(hi, 0.0, length), 0.0});
  }
  return band;
}

RouteBand CatchAllBand(const TrackState& tracked, std::optional<double> heading, double min_speed,
                       double now, const Horizon& horizon, const BandParams& params) {
  RequireValid(horizon, now, tracked.t);
  const Line line = CatchAllLine(tracked, heading, min_speed);
  const Eigen::Vector2d across(-line.dir.y(), line.dir.x());
  const double n = params.sigmas;
  const auto var = [](const Eigen::Matrix2d& P, const Eigen::Vector2d& d) { return d.dot(P * d); };
  const double pos_along = var(tracked.position_cov(), line.dir);
  const double vel_along = var(tracked.velocity_cov(), line.dir);
  const double pos_across = var(tracked.position_cov(), across);
  const double vel_across = var(tracked.velocity_cov(), across);
  std::vector<RouteBandSample> samples;
  samples.reserve(horizon.steps + 1);
  double reach = 0.0;  // farthest the band goes from the tracked position, either way
  for (int k = 0; k <= horizon.steps; ++k) {
    const double t = k * horizon.dt;
    const double d = now - tracked.t + t;
    const double drift = 0.5 * params.catch_all_accel * d * d;
    const double along =
        n * std::sqrt(pos_along + vel_along * d * d) + params.rate_error * line.speed * d + drift;
    const double lateral = n * std::sqrt(pos_across + vel_across * d * d) + drift;
    const double centre = line.speed * d;
    samples.push_back({t, centre - along, centre + along, lateral});
    reach = std::max({reach, std::abs(centre - along), std::abs(centre + along)});
  }
  // the line runs `reach` (+1 m) both ways, its arc origin at the tracked position
  const double half = reach + 1.0;
  RouteBand band{Path({line.origin - half * line.dir, line.origin + half * line.dir}),
                 std::move(samples)};
  for (RouteBandSample& s : band.samples) {
    s.s_lo += half;
    s.s_hi += half;
  }
  return band;
}

std::vector<TimedPose> CatchAllTrajectory(const TrackState& tracked, std::optional<double> heading,
                                          double min_speed, double now, const Horizon& horizon) {
  RequireValid(horizon, now, tracked.t);
  const Line line = CatchAllLine(tracked, heading, min_speed);
  const double h = std::atan2(line.dir.y(), line.dir.x());
  std::vector<TimedPose> poses;
  poses.reserve(horizon.steps + 1);
  for (int k = 0; k <= horizon.steps; ++k) {
    const double t = k * horizon.dt;
    const Eigen::Vector2d p = line.origin + line.speed * (now - tracked.t + t) * line.dir;
    poses.push_back({t, {p.x(), p.y(), h}});
  }
  return poses;
}

std::vector<TimedPose> HypothesisTrajectory(const PhaseProfile& profile, const RouteAnchor& anchor,
                                            double now, const Horizon& horizon) {
  RequireValid(horizon, now, anchor.t);
  std::vector<TimedPose> poses;
  poses.reserve(horizon.steps + 1);
  for (int k = 0; k <= horizon.steps; ++k) {
    const double t = k * horizon.dt;
    const double s = ArcAfter(profile, anchor, now - anchor.t + t, anchor.rate);
    poses.push_back({t, profile.motion().PoseAtArc(s)});
  }
  return poses;
}

}  // namespace ddp::planner
