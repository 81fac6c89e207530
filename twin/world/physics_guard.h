#pragma once

/// @file
/// The physics guard's run-time half (the load-time half is twin/scenario/scenario_limits.h). MuJoCo
/// flags a state only when it is NaN or beyond 1e10 (mjWARN_BADQACC and kin, PhysicsWarning);
/// a contact that explodes can throw the car at 5e5 m/s without either, and the run would go
/// on measuring nonsense (a "goal" reached at 1 s). Bounds far beyond anything a 1/10-scale
/// car does (top speed about 5 m/s) catch that on the step it happens.

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

namespace ddp::twin {

/// What no physical run of the car reaches.
struct PhysicsBounds {
  double max_speed = 100.0;           ///< m/s, linear speed of the body
  double max_angular_speed = 1000.0;  ///< rad/s
  double max_distance = 1e4;          ///< m from the origin (scenario points are within 1e3)
};

/// The simulation left PhysicsBounds: the run cannot be trusted. what() names the body, the
/// value and the simulated time.
class PhysicsUnstable : public std::runtime_error {
 public:
  PhysicsUnstable(double sim_time, const std::string& detail);
  /// Simulated time (s) of the step it happened on.
  double sim_time() const { return sim_time_; }
  /// What left its bounds ("the car moves at 5.2e+05 m/s (bound 100 m/s)").
  const std::string& detail() const { return detail_; }

 private:
  double sim_time_;
  std::string detail_;
};

/// Throws PhysicsUnstable if the free-joint body `body` of m (named `name` in the message)
/// is beyond `bounds` in d. The body must have a free joint.
void CheckFreeBody(const mjModel& m, const mjData& d, int body, const std::string& name,
                   const PhysicsBounds& bounds = {});

}  // namespace ddp::twin
