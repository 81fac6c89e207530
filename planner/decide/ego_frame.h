#pragma once

/// @file
/// The planner solves relative to the ego: arc length is only an offset along the path, so
/// the problem is shifted to put the ego at s = 0 and the plan shifted back. Without it the
/// answer depended on where the car was (issue #12: pedestrian_80_20.json shifted 1e8 m
/// planned `emergency` with Ipopt, whose scaling sees s² ≈ 1e16 in the terminal cost's
/// neighbourhood; a shift of 1e6 m already changed Ipopt's decision step on other problems).
/// Every stage below decide/ (basins, profiles, pairing, the QP) sees the shifted problem.

#include <memory>
#include <vector>

#include "planner/core/plan.h"
#include "planner/core/planning_problem.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

class EgoFrame {
 public:
  /// The frame of `problem`'s ego: offset = ego.s. Keeps a reference to `problem` when the
  /// offset is already 0 (no copy, bit-identical plans), else a shifted copy.
  explicit EgoFrame(const PlanningProblem& problem);
  EgoFrame(const EgoFrame&) = delete;
  EgoFrame& operator=(const EgoFrame&) = delete;

  /// The problem with ego.s = 0 and every obstacle's s_lo, s_hi moved by −offset().
  const PlanningProblem& problem() const { return shifted_ ? *shifted_ : *original_; }
  double offset() const { return offset_; }

  /// Back on the path: s += offset() at every step (v, a, j do not depend on the origin).
  void ToPath(BranchTrajectory* trajectory) const;
  void ToPath(std::vector<PlanBranch>* branches) const;
  /// Into the frame: s −= offset() (a trajectory on the path, e.g. the previous plan's).
  void ToEgo(BranchTrajectory* trajectory) const;

 private:
  const PlanningProblem* original_;
  double offset_;
  std::unique_ptr<PlanningProblem> shifted_;
};

}  // namespace ddp::planner
