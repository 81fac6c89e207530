#pragma once

/// @file
/// An ego speed trajectory over one horizon and the piecewise-constant-jerk dynamics that
/// link its steps (FORMATS.md §2). This is the one place the dynamics are written: the
/// verifier, the backends, the reach envelope and the fallbacks all step through JerkStep.

#include <Eigen/Dense>

#include "planner/core/limits.h"

namespace ddp::planner {

/// The state one step of length dt after `x` under constant jerk `j` (FORMATS.md §2):
///   s' = s + v dt + a dt²/2 + j dt³/6,  v' = v + a dt + j dt²/2,  a' = a + j dt.
/// Evaluated left to right in exactly this order everywhere, so two callers that integrate
/// the same jerks get the same bits.
inline EgoState JerkStep(const EgoState& x, double j, double dt) {
  return {x.s + x.v * dt + x.a * dt * dt / 2 + j * dt * dt * dt / 6,
          x.v + x.a * dt + j * dt * dt / 2, x.a + j * dt};
}

/// The coefficients of JerkStep as a linear map, for solvers that write the dynamics as
/// constraints: x' = A x + B j with A = [1 dt dt²/2; 0 1 dt; 0 0 1], B = [dt³/6; dt²/2; dt].
struct JerkStepCoefficients {
  double dt = 0.0;   ///< A(0,1), A(1,2) and B(2)
  double dt2 = 0.0;  ///< dt²/2: A(0,2) and B(1)
  double dt3 = 0.0;  ///< dt³/6: B(0)
  static JerkStepCoefficients For(double dt) { return {dt, dt * dt / 2, dt * dt * dt / 6}; }
};

/// One branch of a plan: s, v, a at steps 0..N and the jerk j on each of the N steps.
struct BranchTrajectory {
  Eigen::VectorXd s, v, a, j;

  /// A branch sized for `steps` steps, starting at `x0` (step 0); the rest is zero.
  static BranchTrajectory Starting(const EgoState& x0, int steps) {
    BranchTrajectory b;
    b.s = Eigen::VectorXd::Zero(steps + 1);
    b.v = Eigen::VectorXd::Zero(steps + 1);
    b.a = Eigen::VectorXd::Zero(steps + 1);
    b.j = Eigen::VectorXd::Zero(steps);
    b.s[0] = x0.s;
    b.v[0] = x0.v;
    b.a[0] = x0.a;
    return b;
  }

  /// The state at step k.
  EgoState At(int k) const { return {s[k], v[k], a[k]}; }

  /// Sets step k+1 from step k and jerk j (JerkStep).
  void StepFrom(int k, double jerk, double dt) {
    j[k] = jerk;
    const EgoState next = JerkStep(At(k), jerk, dt);
    s[k + 1] = next.s;
    v[k + 1] = next.v;
    a[k + 1] = next.a;
  }
};

}  // namespace ddp::planner
