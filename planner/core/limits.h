#pragma once

/// @file
/// Plain data shared by every stage of the speed planner: the ego's longitudinal state
/// on its reference path, its actuation limits and the cost weights (FORMATS.md §1–2).

namespace ddp::planner {

/// Longitudinal state on the reference path: arc length s (m), speed v (m/s), accel a (m/s²).
struct EgoState {
  double s = 0.0;
  double v = 0.0;
  double a = 0.0;
};

/// Limits that hold at steps 1..N (the measured state at step 0 may lie outside them).
/// Speed is also bounded below by 0: the car never reverses.
struct Limits {
  double v_max = 3.0;
  double a_min = -3.0;
  double a_max = 2.0;
  double j_min = -10.0;
  double j_max = 10.0;
};

/// Weights of the cost  Σ_{k=1..N}[w_v (v_k − v_ref)² + w_a a_k²] + Σ_{k=0..N−1} w_j j_k² − w_s
/// s_N.
struct Weights {
  double v_ref = 3.0;
  double w_v = 1.0;
  double w_a = 1.0;
  double w_j = 0.1;
  double w_s = 0.1;
};

/// One speed-planning horizon: N steps of length dt (step k is at time k·dt).
struct Horizon {
  double dt = 0.1;
  int steps = 50;
};

}  // namespace ddp::planner
