#include "planner/predict/route_anchor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/core/finite.h"

namespace ddp::planner {

void Validate(const RateParams& p) {
  const auto positive = [](double value, const char* field) {
    const std::string name = std::string("prediction rate.") + field;
    RequireFinite(value, name);
    if (!(value > 0.0)) throw std::invalid_argument(name + " must be > 0");
  };
  positive(p.initial_sigma, "initial_sigma");
  positive(p.noise, "noise");
  positive(p.speed_error, "speed_error");
  positive(p.min_speed, "min_speed");
  positive(p.max, "max");
  positive(p.phase_sigmas, "phase_sigmas");
}

PhaseInterval PhaseWindow(const PhaseProfile& profile, double s, double sd,
                          const RateParams& params) {
  const double tolerance = params.phase_sigmas * sd;
  return {profile.PhaseRange(s - tolerance).lo, profile.PhaseRange(s + tolerance).hi};
}

RouteAnchor Reanchor(const PhaseProfile& profile, const std::optional<RouteAnchor>& previous,
                     const TrackState& tracked, const RateParams& params) {
  const Path& route = profile.motion().route();
  RouteAnchor a;
  a.t = tracked.t;
  a.s = route.Project(tracked.position()).s;
  const Eigen::Vector2d tangent = route.TangentAt(a.s);
  a.along_var = tangent.dot(tracked.position_cov() * tangent);
  double guess = tracked.t;
  if (previous) {
    const double dt = std::max(0.0, tracked.t - previous->t);
    guess = previous->phase + previous->rate * dt;
    a.rate = previous->rate;
    a.rate_var = previous->rate_var + params.noise * params.noise * dt;
  } else {
    a.rate = 1.0;
    a.rate_var = params.initial_sigma * params.initial_sigma;
  }
  const PhaseInterval range = PhaseWindow(profile, a.s, std::sqrt(a.along_var), params);
  a.phase = std::clamp(guess, range.lo, range.hi);

  const double v_script = profile.SpeedAt(a.phase);
  const double v_along = tangent.dot(tracked.velocity());
  if (v_script >= params.min_speed && v_along >= params.min_speed) {
    const double var_obs =
        (tangent.dot(tracked.velocity_cov() * tangent) + params.speed_error * params.speed_error) /
        (v_script * v_script);
    const double gain = a.rate_var / (a.rate_var + var_obs);
    a.rate += gain * (v_along / v_script - a.rate);
    a.rate_var *= 1.0 - gain;
  }
  a.rate = std::clamp(a.rate, 0.0, params.max);
  return a;
}

double ArcAfter(const PhaseProfile& profile, const RouteAnchor& anchor, double dt, double rate) {
  const double phase = anchor.phase + rate * dt;
  // where the script ends (its route's end or a final stop) is a place: it ends there,
  // whatever the anchor's tolerance between s and S(φ) (PhaseWindow)
  if (phase >= profile.final_phase()) return std::max(anchor.s, profile.final_arc());
  return anchor.s + profile.ArcAt(phase) - profile.ArcAt(anchor.phase);
}

}  // namespace ddp::planner
