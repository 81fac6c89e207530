#pragma once

/// @file
/// Which agent the camera keeps in view: the one whose ST obstacle binds the plan the car
/// follows. "Binds" is made exact here (BindingObstacle): along the followed branch's
/// profile s(t_k) over the horizon, an obstacle's slack at step k is how far the car's arc
/// length lies outside the interval the obstacle blocks at t_k (max(s_lo − s, s − s_hi); < 0
/// inside it), its slack the least over the steps where it blocks; the obstacle with the
/// least slack binds. The obstacles that count are the followed future's over the whole
/// horizon and, up to the decision step, every planned future's: the trunk [0, t_d] is
/// shared by all branches, so each future's obstacles constrain it (the paper's delayed
/// decision). The camera's focus (ConflictFocus) is the binding agent, or, while the
/// plan has none (the agent has left the path), the agent that bound last as long as its
/// footprint stays within kFocusHoldM of the car's: the closest approach often comes just
/// then, the car passing the pedestrian that has crossed. Otherwise the camera follows the car
/// alone, as before.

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

/// The binding obstacle of plan.branches[followed_branch]: among the obstacles of the future
/// it plans for over the horizon and of every other planned (not dropped) branch's future up
/// to plan.decision_step (`futures` matched to branches by name); nothing when none of them
/// blocks at a step that counts (or the plan has no such branch). Ties: the first.
std::optional<Binding> BindingObstacle(const planner::Plan& plan, int followed_branch,
                                       const std::vector<planner::Future>& futures);

/// How near (footprint clearance, m) the agent that bound last keeps the focus once nothing
/// binds: a few car lengths of a 1/10-scale car.
inline constexpr double kFocusHoldM = 1.5;

/// Keeps the binding agent of the current plan through a run (updated at each planning
/// cycle) and tells where it is now.
class ConflictFocus final {
 public:
  /// After each tick (EpisodeOptions::on_stack): a new plan gives a new binding agent.
  void OnStack(const planner::AutonomyStack& stack);
  /// The focus agent's footprint centre in `world` now: the binding agent, else the one that
  /// bound last while within kFocusHoldM of the car; nothing otherwise.
  std::optional<std::array<double, 2>> Focus(const World& world) const;
  /// The agent that binds the current plan, else the one that bound last; empty: none yet.
  const std::string& agent() const { return agent_; }
  /// Whether agent() binds the current plan.
  bool binding() const { return binding_; }

 private:
  std::string agent_;
  bool binding_ = false;
};

}  // namespace ddp::twin
