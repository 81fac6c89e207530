#include "planner/stack/autonomy_stack.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ddp::planner {

namespace {

std::vector<AgentBelief> MakeBeliefs(const StackConfig& c) {
  std::vector<AgentBelief> beliefs;
  for (const AgentModel& a : c.agents) beliefs.emplace_back(a.name, a.hypotheses, c.prediction);
  return beliefs;
}

}  // namespace

int BranchToFollow(const Plan& plan) {
  int follow = 0;
  for (int i = 1; i < static_cast<int>(plan.branches.size()); ++i) {
    if (plan.branches[i].probability > plan.branches[follow].probability) follow = i;
  }
  return follow;
}

AutonomyStack::AutonomyStack(StackConfig config)
    : config_(std::move(config)),
      horizon_{1.0 / config_.rates.plan_rate_hz, static_cast<int>(config_.rates.HorizonSteps())},
      ticks_per_plan_(TicksPerPlan(config_.rates)),
      estimator_(config_.start),
      beliefs_(MakeBeliefs(config_)),
      planner_(config_.planner_options),
      tracker_(config_.path, config_.tracking) {
  for (const AgentModel& a : config_.agents) {
    if (!(std::isfinite(a.margin) && a.margin >= 0.0)) {
      throw std::invalid_argument("stack agents[" + a.name + "].margin must be >= 0 and finite");
    }
    agent_footprints_.push_back(a.footprint);
    agent_margins_.push_back(a.margin);
  }
  // until the first plan, hold the start speed
  speed_plan_.dt = horizon_.dt;
  speed_plan_.v = Eigen::VectorXd::Constant(horizon_.steps + 1, config_.start.speed);
}

bridge::DriveCommand AutonomyStack::Tick(const TickInput& in) {
  watch_.ego = estimator_.Update(in.now, in.localisation, in.odometry);
  watch_.ego_s = config_.path.Project({watch_.ego.pose.x, watch_.ego.pose.y}).s;
  watch_.planned = PlansThisTick();
  if (watch_.planned) PlanCycle(in);
  ++tick_;
  const TrackingCommand cmd =
      tracker_.Command(watch_.ego.pose, watch_.ego.speed, speed_plan_, in.now);
  watch_.command = {cmd.speed, cmd.steering};
  return watch_.command;
}

void AutonomyStack::PlanCycle(const TickInput& in) {
  // observation → prediction
  for (size_t i = 0; i < beliefs_.size(); ++i) {
    if (i < in.observations.size() && in.observations[i]) beliefs_[i].Update(*in.observations[i]);
  }
  // ST obstacles per agent and hypothesis → joint futures → one problem
  watch_.obstacles =
      PredictObstacles(beliefs_, agent_footprints_, agent_margins_, config_.path,
                       config_.ego_footprint, in.now, horizon_);
  ProblemFrame frame;
  frame.horizon = horizon_;
  frame.ego = {watch_.ego_s, std::max(0.0, watch_.ego.speed),
               std::clamp(planned_a_next_, config_.limits.a_min, config_.limits.a_max)};
  frame.limits = config_.limits;
  frame.weights = config_.weights;
  frame.planner = config_.planner;
  watch_.problem = AssembleProblem(frame, beliefs_, watch_.obstacles, in.now);
  watch_.plan = planner_.MakePlan(watch_.problem);
  watch_.plan_stamp = in.now;
  ++watch_.cycles;
  // follow the trunk, then the branch of the most probable future
  watch_.followed_branch = BranchToFollow(watch_.plan);
  const BranchTrajectory& follow = watch_.plan.branches[watch_.followed_branch].trajectory;
  speed_plan_.stamp = in.now;
  speed_plan_.v = follow.v;
  planned_a_next_ = follow.a[1];
}

}  // namespace ddp::planner
