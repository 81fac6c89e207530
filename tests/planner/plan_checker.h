#pragma once

// A test-side checker of plans against their problems, written from interfaces.md §1–2 alone
// and sharing no code with the planner: dynamics, limits, each branch outside its future's
// obstacles on the side it declares, the identical trunk up to d, and the cost as defined.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ddp::planner::testing {

struct CheckOptions {
  double tol = 1e-4;         // interfaces.md §2 tolerance
  bool check_limits = true;  // ok plans: always; emergency stops may exceed jerk limits
  bool check_dynamics = true;
};

/// Empty when the plan satisfies its problem; otherwise one message per violation.
std::vector<std::string> CheckPlan(const nlohmann::json& problem, const nlohmann::json& plan,
                                   const CheckOptions& options = {});

/// The cost of interfaces.md §2 recomputed from the plan's branches.
double RecomputeCost(const nlohmann::json& problem, const nlohmann::json& plan);

}  // namespace ddp::planner::testing
