#pragma once

/// @file
/// The paper's fast piecewise-linear approximate speed profile inside one basin's bounds
/// (Algorithms 1–3, §IV "Quick evaluation of constraints" and appendix): pad the corridor by
/// the largest possible safety margin, then split a straight proposal at its largest violation
/// of the lower or upper bound, alternating between the two, until no part violates either.

#include <Eigen/Dense>
#include <optional>

namespace ddp::planner {

/// A piecewise-linear arc-length profile over the steps of a horizon.
struct ApproxProfile {
  /// s[k] for steps k = 0..N; s[0] is the measured start s0.
  Eigen::VectorXd s;
  /// Algorithm 1's max_margin: min over steps 1..N of (ub − lb)/2, the padding applied.
  double margin = 0.0;
};

/// Algorithm 1 (approximate profile from bounds). lb and ub hold N+1 ≥ 2 entries for steps
/// 0..N; entry 0 belongs to the measured state and is not checked (the start point (0, s0) is
/// fixed and may lie outside the padded bounds). The end point is (N, ub[N] − margin). The
/// result never violates the padded bounds lb + margin ≤ s ≤ ub − margin at steps 1..N and
/// is linear between its split points, each of which lies on a padded bound.
/// Returns nullopt when the bounds cross (margin < 0). Throws std::invalid_argument when the
/// sizes differ or are below 2, or when lb, ub or s0 holds a value that is not finite (clip
/// infinite bounds to kinematic limits first). Runs in O(N · splits) time, O(N) memory.
std::optional<ApproxProfile> ApproximateProfile(const Eigen::VectorXd& lb,
                                                const Eigen::VectorXd& ub, double s0);

}  // namespace ddp::planner
