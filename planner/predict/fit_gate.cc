#include "planner/predict/fit_gate.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "planner/core/finite.h"

namespace ddp::planner {

void Validate(const GateParams& p) {
  const auto finite = [](double value, const char* field) {
    RequireFinite(value, std::string("prediction gate.") + field);
  };
  finite(p.enter, "enter");
  finite(p.exit, "exit");
  finite(p.lateral_error, "lateral_error");
  finite(p.speed_error, "speed_error");
  finite(p.heading_error, "heading_error");
  if (!(p.enter > 0.0)) throw std::invalid_argument("prediction gate.enter must be > 0");
  if (!(p.exit > 0.0)) throw std::invalid_argument("prediction gate.exit must be > 0");
  if (p.exit > p.enter) throw std::invalid_argument("prediction gate.exit must be <= enter");
  if (p.cycles < 1) throw std::invalid_argument("prediction gate.cycles must be >= 1");
  if (p.lateral_error < 0.0 || p.speed_error < 0.0 || p.heading_error < 0.0) {
    throw std::invalid_argument(
        "prediction gate.lateral_error, speed_error and heading_error must be >= 0");
  }
}

double RouteFitStatistic(const Path& route, const TrackState& tracked, const GateParams& p) {
  const Eigen::Vector2d pos = tracked.position();
  const PathProjection proj = route.Project(pos);
  const Eigen::Vector2d d = pos - route.PointAt(proj.s);
  const Eigen::Vector2d tangent = route.TangentAt(proj.s);
  const Eigen::Vector2d normal(-tangent.y(), tangent.x());
  const Eigen::Matrix2d C =
      tracked.position_cov() + p.lateral_error * p.lateral_error * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d v = tracked.velocity();
  const double across = normal.dot(v);
  const double var_across = normal.dot(tracked.velocity_cov() * normal) +
                            p.speed_error * p.speed_error +
                            p.heading_error * p.heading_error * v.squaredNorm();
  const double position_term = d.dot(C.ldlt().solve(d));
  // var_across > 0 unless every error is 0 and the track is exact: then any speed across fails
  const double velocity_term = var_across > 0.0 ? across * across / var_across
                               : across == 0.0  ? 0.0
                                                : std::numeric_limits<double>::infinity();
  return position_term + velocity_term;
}

FitGate::FitGate(GateParams params) : params_(params) { Validate(params_); }

bool FitGate::Step(const std::vector<double>& statistics) {
  const double best = statistics.empty() ? std::numeric_limits<double>::infinity()
                                         : *std::min_element(statistics.begin(), statistics.end());
  // count the observations that argue for switching; one that does not resets the count
  const bool against = catch_all_ ? best < params_.exit : best > params_.enter;
  run_ = against ? run_ + 1 : 0;
  if (run_ >= params_.cycles) {
    catch_all_ = !catch_all_;
    run_ = 0;
  }
  return catch_all_;
}

}  // namespace ddp::planner
