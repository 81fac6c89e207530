#pragma once

/// @file
/// The rectangle a vehicle or an agent occupies around its reference point: the ego's around
/// its rear axle, an agent's around its centre (planner/predict/st_geometry turns the two into
/// ST obstacles).

namespace ddp::planner {

/// A rectangular footprint around a reference point.
struct Footprint {
  double length = 0.0;  ///< extent along the heading (m), > 0
  double width = 0.0;   ///< extent across the heading (m), > 0
  /// Distance from the reference point forward along the heading to the rectangle's centre:
  /// positive for the ego, whose reference point is its rear axle; 0 for an agent whose pose
  /// is its centre.
  double center_offset = 0.0;
};

}  // namespace ddp::planner
