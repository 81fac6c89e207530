#include "planner/geometry/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace ddp::planner {

Path::Path(std::vector<Point2> points) : points_(std::move(points)) {
  if (points_.size() < 2) {
    throw std::invalid_argument("path needs at least two points, got " +
                                std::to_string(points_.size()));
  }
  cumulative_.reserve(points_.size());
  cumulative_.push_back(0.0);
  for (size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw std::invalid_argument("path point " + std::to_string(i) + " is not finite");
    }
    if (i == 0) continue;
    const double len = (points_[i] - points_[i - 1]).norm();
    if (len <= 1e-9) {
      throw std::invalid_argument("path points " + std::to_string(i - 1) + " and " +
                                  std::to_string(i) + " coincide");
    }
    cumulative_.push_back(cumulative_.back() + len);
  }
}

int Path::SegmentAt(double s) const {
  const int last = static_cast<int>(points_.size()) - 2;
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const int i = static_cast<int>(it - cumulative_.begin()) - 1;
  return std::clamp(i, 0, last);
}

Eigen::Vector2d Path::TangentAt(double s) const {
  const int i = SegmentAt(s);
  return (points_[i + 1] - points_[i]) / (cumulative_[i + 1] - cumulative_[i]);
}

double Path::HeadingAt(double s) const {
  const Eigen::Vector2d t = TangentAt(s);
  return std::atan2(t.y(), t.x());
}

Point2 Path::PointAt(double s) const {
  const int i = SegmentAt(s);
  return points_[i] + (s - cumulative_[i]) * TangentAt(s);
}

PathProjection Path::Project(const Point2& p) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d seg = points_[i + 1] - points_[i];
    const double len = cumulative_[i + 1] - cumulative_[i];
    const double u = std::clamp((p - points_[i]).dot(seg) / (len * len), 0.0, 1.0);
    const Point2 q = points_[i] + u * seg;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.s = cumulative_[i] + u * len;
      const Eigen::Vector2d r = p - q;
      // sign from the 2D cross product tangent × offset
      best.lateral = (seg.x() * r.y() - seg.y() * r.x()) >= 0 ? std::sqrt(d2) : -std::sqrt(d2);
    }
  }
  best.distance = std::sqrt(best_d2);
  return best;
}

}  // namespace ddp::planner
