#include "twin/world/oriented_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ddp::twin {
namespace {

using Eigen::Vector2d;

// distance from p to the segment [a, b]
double PointSegmentDistance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// true when the projections of a and b on axis overlap (separating-axis test)
bool ProjectionsOverlap(const std::array<Vector2d, 4>& a, const std::array<Vector2d, 4>& b,
                        const Vector2d& axis) {
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo;
  double b_lo = a_lo, b_hi = -a_lo;
  for (int i = 0; i < 4; ++i) {
    const double pa = a[i].dot(axis), pb = b[i].dot(axis);
    a_lo = std::min(a_lo, pa), a_hi = std::max(a_hi, pa);
    b_lo = std::min(b_lo, pb), b_hi = std::max(b_hi, pb);
  }
  return a_lo <= b_hi && b_lo <= a_hi;
}

}  // namespace

std::array<Vector2d, 4> Corners(const OrientedBox& f) {
  const Vector2d u(std::cos(f.heading), std::sin(f.heading));
  const Vector2d n(-u.y(), u.x());
  const Vector2d hl = 0.5 * f.length * u, hw = 0.5 * f.width * n;
  return {f.centre - hl - hw, f.centre + hl - hw, f.centre + hl + hw, f.centre - hl + hw};
}

bool Overlap(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = Corners(a), cb = Corners(b);
  // two convex polygons are disjoint iff one of their edge normals separates them
  for (const double heading : {a.heading, b.heading}) {
    const Vector2d u(std::cos(heading), std::sin(heading));
    if (!ProjectionsOverlap(ca, cb, u) || !ProjectionsOverlap(ca, cb, Vector2d(-u.y(), u.x()))) {
      return false;
    }
  }
  return true;
}

double Distance(const OrientedBox& a, const OrientedBox& b) {
  if (Overlap(a, b)) return 0.0;
  // for disjoint convex polygons the closest pair involves a vertex of one of them
  const auto ca = Corners(a), cb = Corners(b);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, PointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, PointSegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return d;
}

}  // namespace ddp::twin
