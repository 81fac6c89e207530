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

AutonomyStack::AutonomyStack(StackConfig config)
    : config_(std::move(config)),
      horizon_{1.0 / config_.rates.plan_rate_hz, static_cast<int>(config_.rates.HorizonSteps())},
      ticks_per_plan_(TicksPerPlan(config_.rates)),
      estimator_(config_.start),
      beliefs_(MakeBeliefs(config_)),
      planner_(config_.planner_options),
      tracker_(config_.path, config_.tracking),
      sent_(config_.actuation_latency) {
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
  planned_a_ = Eigen::VectorXd::Zero(horizon_.steps + 1);
}

bridge::DriveCommand AutonomyStack::Tick(const TickInput& in) {
  watch_.ego = estimator_.Update(in.now, in.localisation, in.odometry);
  watch_.ego_s = config_.path.Project({watch_.ego.pose.x, watch_.ego.pose.y}).s;
  watch_.planned = PlansThisTick();
  if (watch_.planned) PlanCycle(in);
  ++tick_;
  // the command acts one latency from now: ask for the plan's speed then
  const TrackingCommand cmd = tracker_.Command(watch_.ego.pose, watch_.ego.speed, speed_plan_,
                                               in.now + config_.actuation_latency);
  watch_.command = {cmd.speed, cmd.steering};
  sent_.Push({in.now, cmd.speed});
  return watch_.command;
}

void AutonomyStack::PlanCycle(const TickInput& in) {
  // delay compensation: the plan starts when this tick's command acts, from the estimate
  // rolled through the commands still in flight
  const double stamp = in.now + config_.actuation_latency;
  const EgoState start =
      RollThroughCommands({watch_.ego_s, std::max(0.0, watch_.ego.speed), 0.0}, in.now, sent_,
                          config_.limits, 1.0 / config_.rates.track_rate_hz);
  watch_.in_flight.assign(sent_.commands().begin(), sent_.commands().end());
  // observation → prediction at the plan's time
  for (size_t i = 0; i < beliefs_.size(); ++i) {
    if (i < in.observations.size() && in.observations[i]) beliefs_[i].Update(*in.observations[i]);
  }
  // ST obstacles per agent and hypothesis → joint futures → one problem
  watch_.obstacles = PredictObstacles(beliefs_, agent_footprints_, agent_margins_, config_.path,
                                      config_.ego_footprint, stamp, horizon_);
  ProblemFrame frame;
  frame.horizon = horizon_;
  // the acceleration the last plan has at the new step 0 (what the car is doing then)
  SpeedPlan accel{speed_plan_.stamp, speed_plan_.dt, planned_a_};
  frame.ego = {
      start.s, start.v,
      std::clamp(PlannedSpeedAt(accel, stamp), config_.limits.a_min, config_.limits.a_max)};
  frame.limits = config_.limits;
  frame.weights = config_.weights;
  frame.planner = config_.planner;
  watch_.problem = AssembleProblem(frame, beliefs_, watch_.obstacles, stamp);
  if (config_.failsafe) {
    // the set no stop may meet: every future of every agent (its hypotheses' bands, or the
    // catch-all in force) that the observations have not ruled out (a probability under the
    // floor that drops futures from the plan). most_likely guards only the future it plans
    // for: it is the paper's baseline that bets on one future, and guarding it against the
    // others made it a contingency planner (fallbacks in 90 % of its report runs, P7 lost)
    FailsafeRequest request;
    const bool only_likely = config_.planner == PlannerKind::kMostLikely;
    for (size_t i = 0; i < watch_.obstacles.size(); ++i) {
      const AgentBelief& b = beliefs_[i];
      int likely = 0;  // the agent's most probable future, the first among equals
      for (int f = 1; f < b.FutureCount(); ++f) {
        if (b.FutureProbability(f) > b.FutureProbability(likely)) likely = f;
      }
      for (size_t f = 0; f < watch_.obstacles[i].size(); ++f) {
        const int future = static_cast<int>(f);
        if (b.FutureProbability(future) < config_.planner_options.probability_floor) continue;
        if (only_likely && future != likely) continue;
        const std::vector<StObstacle>& o = watch_.obstacles[i][f];
        request.occupancy.insert(request.occupancy.end(), o.begin(), o.end());
      }
    }
    // what the car does until the next cycle's command acts is committed: one cycle of steps
    request.committed_steps = 1;
    watch_.plan = planner_.MakePlan(watch_.problem, request);
  } else {
    watch_.plan = planner_.MakePlan(watch_.problem);
  }
  watch_.plan_stamp = stamp;
  ++watch_.cycles;
  // follow the trunk, then the branch of the most probable future
  watch_.followed_branch = BranchToFollow(watch_.plan);
  const BranchTrajectory& follow = watch_.plan.branches[watch_.followed_branch].trajectory;
  speed_plan_.stamp = stamp;
  speed_plan_.v = follow.v;
  planned_a_ = follow.a;
}

}  // namespace ddp::planner
