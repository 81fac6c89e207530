#include "planner/cells/trajectory_sides.h"

#include "planner/cells/obstacle_steps.h"

namespace ddp::planner {

std::vector<Side> ClassifySides(const BranchTrajectory& trajectory, const Future& future,
                                const Horizon& horizon, const Limits& limits) {
  constexpr double kTol = 1e-4;  // FORMATS.md §2 tolerance
  std::vector<Side> sides;
  for (const StObstacle& o : future.obstacles) {
    // the same per-step bounds the basins gave the QP (continuous time)
    const ObstacleSteps os = StepIntervals(o, horizon, limits);
    bool before = true, after = true;
    for (size_t i = 0; i < os.steps.size(); ++i) {
      const double s = trajectory.s[os.steps[i]];
      before = before && s >= os.intervals[i].hi - kTol;
      after = after && s <= os.intervals[i].lo + kTol;
    }
    sides.push_back(after ? Side::kAfter : before ? Side::kBefore : Side::kNone);
  }
  return sides;
}

}  // namespace ddp::planner
