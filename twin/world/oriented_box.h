#pragma once

/// @file
/// Planar footprints (oriented rectangles) and the distance between them: the clearance that
/// run metrics report (FORMATS.md §4, min_clearance_m: 0 when the footprints touch).

#include <Eigen/Dense>
#include <array>

namespace ddp::twin {

/// An oriented rectangle in the ground plane.
struct OrientedBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< centre (m)
  double heading = 0.0;                              ///< direction of the length axis (rad)
  double length = 0.0;                               ///< extent along the heading (m)
  double width = 0.0;                                ///< extent across it (m)
};

/// The four corners, counter-clockwise starting at the rear right.
std::array<Eigen::Vector2d, 4> Corners(const OrientedBox& f);

/// True when the two rectangles share at least one point (touching counts).
bool Overlap(const OrientedBox& a, const OrientedBox& b);

/// Euclidean distance between the two rectangles as point sets: 0 when they overlap or touch.
double Distance(const OrientedBox& a, const OrientedBox& b);

}  // namespace ddp::twin
