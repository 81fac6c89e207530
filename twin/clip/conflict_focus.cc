#include "twin/clip/conflict_focus.h"

#include <algorithm>
#include <limits>

namespace ddp::twin {

std::optional<Binding> BindingObstacle(const planner::Plan& plan, int followed_branch,
                                       const std::vector<planner::Future>& futures) {
  if (followed_branch < 0 || followed_branch >= static_cast<int>(plan.branches.size())) {
    return std::nullopt;
  }
  const Eigen::VectorXd& s = plan.branches[followed_branch].trajectory.s;
  std::optional<Binding> best;
  for (const planner::PlanBranch& branch : plan.branches) {
    if (branch.dropped) continue;  // not planned for: it constrains nothing
    const bool own = &branch == &plan.branches[followed_branch];
    const auto future = std::find_if(futures.begin(), futures.end(), [&](const planner::Future& f) {
      return f.name == branch.future;
    });
    if (future == futures.end()) continue;
    // the trunk (steps up to t_d) is shared by every branch: every future's obstacles bound
    // it; after t_d only the followed future's
    const int last = own ? static_cast<int>(s.size()) - 1
                         : std::min(plan.decision_step, static_cast<int>(s.size()) - 1);
    for (const planner::StObstacle& o : future->obstacles) {
      double slack = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= last; ++k) {
        const std::optional<planner::SInterval> blocked = o.BlockedAt(k * plan.horizon.dt);
        if (blocked) slack = std::min(slack, std::max(blocked->lo - s[k], s[k] - blocked->hi));
      }
      if (slack < std::numeric_limits<double>::infinity() && (!best || slack < best->slack_m)) {
        best = Binding{o.agent, slack};
      }
    }
  }
  return best;
}

void ConflictFocus::OnStack(const planner::AutonomyStack& stack) {
  const planner::StackWatch& w = stack.watch();
  if (!w.planned) return;
  const std::optional<Binding> b = BindingObstacle(w.plan, w.followed_branch, w.problem.futures);
  binding_ = b.has_value();
  if (b) agent_ = b->agent;
}

std::optional<std::array<double, 2>> ConflictFocus::Focus(const World& world) const {
  if (agent_.empty()) return std::nullopt;
  for (int i = 0; i < world.agent_count(); ++i) {
    if (world.agents()[i].name != agent_) continue;
    if (!binding_ && world.Clearance(i) > kFocusHoldM) return std::nullopt;
    const planner::Pose2 pose = world.AgentPose(i);
    return std::array<double, 2>{pose.x, pose.y};
  }
  return std::nullopt;
}

}  // namespace ddp::twin
