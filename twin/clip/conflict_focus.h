#pragma once

/// @file
/// Which agent the camera keeps in view: the one whose ST obstacle binds the plan the car
/// follows. "Binds" is made exact here (BindingObstacle): along the followed branch's
/// profile s(t_k) over the horizon, an obstacle's slack at step k is how far the car's arc
/// length lies outside the interval the obstacle blocks at t_k (max(s_lo − s, s − s_hi); < 0
/// inside it), its slack the least over the steps where it blocks; the obstacle with the
/// least slack binds. A plan with no obstacle in its followed future has none: the camera
/// follows the car alone, as before.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/plan.h"
#include "planner/core/st_obstacle.h"
#include "planner/stack/autonomy_stack.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// The obstacle that binds a branch and by how much.
struct Binding {
  std::string agent;     ///< the obstacle's agent
  double slack_m = 0.0;  ///< its least slack over the horizon (m); < 0: the profile enters it
};

/// The binding obstacle of plan.branches[followed_branch] among the obstacles of the future
/// it plans for (`futures`, matched by name), or nothing when that future has none that
/// blocks at any step of the horizon (or the plan has no such branch). Ties: the first.
std::optional<Binding> BindingObstacle(const planner::Plan& plan, int followed_branch,
                                       const std::vector<planner::Future>& futures);

/// Keeps the binding agent of the current plan through a run (updated at each planning
/// cycle) and tells where it is now.
class ConflictFocus final {
 public:
  /// After each tick (EpisodeOptions::on_stack): a new plan gives a new binding agent.
  void OnStack(const planner::AutonomyStack& stack);
  /// The binding agent's footprint centre in `world` now; nothing without one.
  std::optional<std::array<double, 2>> Focus(const World& world) const;
  /// The binding agent's name; empty without one.
  const std::string& agent() const { return agent_; }

 private:
  std::string agent_;
};

}  // namespace ddp::twin
