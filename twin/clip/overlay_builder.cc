#include "twin/clip/overlay_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "twin/world/world_xml.h"

namespace ddp::twin {

namespace {

// the trunk is the ego's own colour family (the ego body is blue), brighter
constexpr render::Rgba kTrunk{0.35f, 0.75f, 1.0f, 1.0f};

render::StatusLevel Level(planner::PlanStatus status) {
  switch (status) {
    case planner::PlanStatus::kOk:
      return render::StatusLevel::kOk;
    case planner::PlanStatus::kFallback:
      return render::StatusLevel::kFallback;
    case planner::PlanStatus::kEmergency:
      return render::StatusLevel::kEmergency;
  }
  return render::StatusLevel::kEmergency;
}

// steps [k0, k1] of a branch: as an ST curve (t relative to the plan) and as world xy
void AddBranch(const planner::BranchTrajectory& b, int k0, int k1, double dt,
               const planner::Path& path, render::Rgba colour, float width, bool trunk,
               render::OverlayFrame* out) {
  render::StCurve curve;
  curve.colour = colour;
  render::Polyline line;
  line.colour = colour;
  line.width_px = width;
  line.z = 0.05;  // above the agents' predictions
  for (int k = k0; k <= k1 && k < b.s.size(); ++k) {
    curve.t.push_back(k * dt);
    curve.s.push_back(b.s[k]);
    const planner::Point2 p = path.PointAt(b.s[k]);
    line.xy.push_back({p.x(), p.y()});
  }
  out->paths.push_back(std::move(line));
  if (trunk) {
    out->st.trunk = std::move(curve);
  } else {
    out->st.branches.push_back(std::move(curve));
  }
}

}  // namespace

render::Rgba FutureColour(int j) { return render::PaletteColour(j); }

OverlayBuilder::OverlayBuilder(OverlayIdentity identity) {
  frame_.hud.scenario = std::move(identity.scenario);
  frame_.hud.planner = std::move(identity.planner);
  frame_.hud.truth = std::move(identity.truth);
}

void OverlayBuilder::OnStart(double speed_mps) { frame_.hud.speed_mps = speed_mps; }

void OverlayBuilder::OnStack(const planner::AutonomyStack& stack, double t) {
  const planner::StackWatch& w = stack.watch();
  frame_.hud.speed_mps = w.ego.speed;
  frame_.speed.t.push_back(t);
  frame_.speed.v.push_back(w.ego.speed);
  frame_.speed.v_max = stack.config().limits.v_max;
  if (w.planned || !have_plan_) OnPlan(stack);
}

void OverlayBuilder::OnPlan(const planner::AutonomyStack& stack) {
  have_plan_ = true;
  const planner::StackWatch& w = stack.watch();
  const planner::Plan& plan = w.plan;
  const planner::Horizon& h = stack.horizon();
  const double reveal = w.problem.decision.reveal_time;

  // HUD: the plan's decision time, the problem's reveal time, the status as a badge
  render::HudFields& hud = frame_.hud;
  hud.decision_time_s = plan.decision_step * h.dt;
  hud.reveal_time_s.reset();
  if (std::isfinite(reveal)) hud.reveal_time_s = reveal;
  hud.status = planner::ToString(plan.status);
  hud.status_level = Level(plan.status);
  hud.notes.clear();
  hud.followed_future.reset();
  if (!plan.branches.empty()) hud.followed_future = w.followed_branch;

  frame_.paths.clear();
  // each agent's prediction per hypothesis from its last observation, shaded by posterior
  const std::vector<planner::AgentBelief>& beliefs = stack.beliefs();
  int colour_index = 0;
  frame_.tints.clear();
  for (int a = 0; a < static_cast<int>(beliefs.size()); ++a) {
    const planner::AgentBelief& belief = beliefs[a];
    const std::vector<double>& p = belief.probabilities();
    // the body wears its most likely hypothesis' colour (the first of equals), as its path
    const int likely = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    frame_.tints.push_back(
        {AgentBodyName(a), kAgentPaintGroup, FutureColour(colour_index + likely)});
    for (int i = 0; i < static_cast<int>(belief.hypotheses().size()); ++i, ++colour_index) {
      if (!belief.last_observation()) continue;  // nothing seen yet: nothing to predict from
      render::Polyline line;
      line.colour = render::WithProbability(FutureColour(colour_index), p[i]);
      line.width_px = static_cast<float>(1.5 + 3.0 * p[i]);
      for (const planner::TimedPose& tp : belief.Predict(i, w.plan_stamp, h)) {
        line.xy.push_back({tp.pose.x, tp.pose.y});
      }
      frame_.paths.push_back(std::move(line));
    }
  }

  // ST inset: every future's obstacles in its colour
  render::StInset& st = frame_.st;
  st = {};
  st.horizon_s = h.steps * h.dt;
  st.decision_time_s = hud.decision_time_s;
  st.reveal_time_s = hud.reveal_time_s;
  for (int j = 0; j < static_cast<int>(w.problem.futures.size()); ++j) {
    const planner::Future& future = w.problem.futures[j];
    render::StFuture f;
    f.name = future.name;
    f.probability = future.probability;
    f.colour = FutureColour(j);
    for (const planner::StObstacle& o : future.obstacles) {
      render::StBand band;
      for (const planner::BandSample& sample : o.samples) {
        band.t.push_back(sample.t);
        band.s_lo.push_back(sample.s_lo);
        band.s_hi.push_back(sample.s_hi);
      }
      f.obstacles.push_back(std::move(band));
    }
    st.futures.push_back(std::move(f));
  }

  // the ego's plan: branches from the decision step in their future's colour (the followed
  // one wider), then the shared trunk on top
  if (plan.branches.empty()) return;
  const planner::Path& path = stack.config().path;
  const int d = plan.decision_step;
  for (int j = 0; j < static_cast<int>(plan.branches.size()); ++j) {
    const planner::PlanBranch& b = plan.branches[j];
    const render::Rgba colour = render::WithProbability(FutureColour(j), b.probability);
    AddBranch(b.trajectory, d, plan.horizon.steps, plan.horizon.dt, path, colour,
              j == w.followed_branch ? 4.0f : 2.5f, false, &frame_);
  }
  AddBranch(plan.branches[w.followed_branch].trajectory, 0, d, plan.horizon.dt, path, kTrunk, 5.0f,
            true, &frame_);
}

}  // namespace ddp::twin
