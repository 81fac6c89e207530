#pragma once

/// @file
/// A planar polyline parametrised by arc length: the ego's reference path, an agent's
/// hypothesised route. Beyond its ends the path continues straight along the end segments.

#include <Eigen/Dense>
#include <vector>

namespace ddp::planner {

/// A point of the plane (m).
using Point2 = Eigen::Vector2d;

/// Where a point lies relative to a path.
struct PathProjection {
  double s = 0.0;         ///< arc length of the closest point (clamped to [0, length])
  double lateral = 0.0;   ///< signed offset, positive to the left of the direction of travel
  double distance = 0.0;  ///< Euclidean distance to the closest point
};

/// Immutable polyline with precomputed cumulative arc length.
class Path final {
 public:
  /// Throws std::invalid_argument if there are fewer than two points, a coordinate is not
  /// finite, or two consecutive points coincide (the heading would be undefined).
  explicit Path(std::vector<Point2> points);

  double length() const { return cumulative_.back(); }
  const std::vector<Point2>& points() const { return points_; }

  /// Point at arc length s; extrapolated along the first/last segment outside [0, length].
  Point2 PointAt(double s) const;
  /// Unit tangent of the segment containing s (end segments outside the path).
  Eigen::Vector2d TangentAt(double s) const;
  /// Heading (rad, atan2 of the tangent) at s.
  double HeadingAt(double s) const;
  /// Closest point of the path (within [0, length]) to p.
  PathProjection Project(const Point2& p) const;
  /// Index of the segment that contains arc length s (clamped to valid segments).
  int SegmentAt(double s) const;
  /// Arc length at the start of segment i (i in [0, points-1]).
  double SegmentStart(int i) const { return cumulative_[i]; }

 private:
  std::vector<Point2> points_;
  std::vector<double> cumulative_;  // arc length at each point
};

}  // namespace ddp::planner
