#include "twin/world/physics_guard.h"

#include <cmath>

#include "twin/io/number_format.h"

namespace ddp::twin {
namespace {

// the messages' spellings (twin/io/number_format.h); named here so the throws read short
std::string Fmt(double v) { return FormatGeneral(v, 4); }
std::string TimeText(double t) { return FormatFixed(t, 3); }

}  // namespace

PhysicsUnstable::PhysicsUnstable(double sim_time, const std::string& detail)
    : std::runtime_error("the simulation diverged at t = " + TimeText(sim_time) + " s: " + detail +
                         "; the run cannot be trusted"),
      sim_time_(sim_time),
      detail_(detail) {}

void CheckFreeBody(const mjModel& m, const mjData& d, int body, const std::string& name,
                   const PhysicsBounds& bounds) {
  const int joint = m.body_jntadr[body];
  const mjtNum* q = d.qpos + m.jnt_qposadr[joint];
  const mjtNum* v = d.qvel + m.jnt_dofadr[joint];
  const double distance = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double spin = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
  // negated comparisons: a NaN is out of bounds too
  if (!(speed <= bounds.max_speed)) {
    throw PhysicsUnstable(d.time, name + " moves at " + Fmt(speed) + " m/s (bound " +
                                      Fmt(bounds.max_speed) + " m/s)");
  }
  if (!(spin <= bounds.max_angular_speed)) {
    throw PhysicsUnstable(d.time, name + " spins at " + Fmt(spin) + " rad/s (bound " +
                                      Fmt(bounds.max_angular_speed) + " rad/s)");
  }
  if (!(distance <= bounds.max_distance)) {
    throw PhysicsUnstable(d.time, name + " is " + Fmt(distance) + " m from the origin (bound " +
                                      Fmt(bounds.max_distance) + " m)");
  }
}

}  // namespace ddp::twin
