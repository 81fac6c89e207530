#pragma once

// A test-side checker of plans against their problems, written from FORMATS.md §1–2 and the
// README's "plan JSON beyond FORMATS.md §2" alone, sharing no code with the planner:
// every number finite, dynamics, limits, each branch outside its future's obstacles on the
// side it declares, the identical trunk up to d, and the cost as defined.
//
// The rules follow the plan's status:
//  - `ok`: dynamics at every step, limits at steps 1..N (they are the QP's hard constraints,
//    so they hold even when the measured start lies outside them), planned sides hold.
//  - `emergency` (a jerk-limited stop at a_min): jerk within its limits and v ≥ 0 at every
//    step; the dynamics hold except at one step where the car comes to rest (v and a set to
//    0, s advancing by at most v·dt), after which it stays at rest; an acceleration that
//    starts outside [a_min, a_max] never moves further out, never rises above max(a_0, 0),
//    and the speed never rises while the acceleration is ≤ 0.
//  - `fallback`: the previous plan's most probable branch shifted one step (so `previous`
//    must be given): steps 0..N−1 equal its steps 1..N, the appended step keeps the dynamics
//    (v clamped at 0 allowed), its jerk within the limits and |a_N| ≤ |a_{N−1}|.
//  - Branches not planned to a side (emergency, fallback, dropped futures) carry after-the-fact
//    sides: `before`/`after` must hold, and `none` must really meet the obstacle.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ddp::planner::testing {

struct CheckOptions {
  double tol = 1e-4;         // FORMATS.md §2 tolerance
  bool check_limits = true;  // the status's limit rules (above)
  bool check_dynamics = true;
  /// The plan made just before by the same planner: needed to check a `fallback` plan.
  const nlohmann::json* previous = nullptr;
};

/// Empty when the plan satisfies its problem; otherwise one message per violation.
std::vector<std::string> CheckPlan(const nlohmann::json& problem, const nlohmann::json& plan,
                                   const CheckOptions& options = {});

/// The cost of FORMATS.md §2 recomputed from the plan's branches.
double RecomputeCost(const nlohmann::json& problem, const nlohmann::json& plan);

}  // namespace ddp::planner::testing
