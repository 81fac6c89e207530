#pragma once

/// @file
/// Reference backend of the multi-future QP: the scenario tree handed to Ipopt (MUMPS)
/// as a sparse NLP with exact, constant derivatives. Slow (tens of ms) but independent of
/// the fast backend, so tests can hold one against the other.

#include <memory>
#include <string>

#include "planner/qp/qp_solver.h"

namespace ddp::planner {

/// Solves MultiFutureQp with Ipopt. Variables are s, v, a and the incoming jerk of every
/// tree node after step 0 (the trunk once); the dynamics are equality constraints and the
/// limits and corridors are variable bounds. Options are fixed in code (./ipopt.opt is
/// ignored); answers are checked with MaxViolation before they count as optimal.
class IpoptQpSolver final : public QpSolver {
 public:
  IpoptQpSolver();
  ~IpoptQpSolver() override;
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  /// "ipopt".
  std::string name() const override { return "ipopt"; }

  /// Solves the QP; throws std::invalid_argument (naming the field) on a malformed problem.
  QpSolution Solve(const MultiFutureQp& problem) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ddp::planner
