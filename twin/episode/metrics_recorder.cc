#include "twin/episode/metrics_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ddp::twin {

MetricsRecorder::MetricsRecorder(RunMetrics identity, double plan_rate_hz)
    : m_(std::move(identity)), plan_rate_hz_(plan_rate_hz) {
  m_.min_clearance_m = std::numeric_limits<double>::infinity();
  m_.min_speed_mps = std::numeric_limits<double>::infinity();
  m_.min_decision_time_s = std::numeric_limits<double>::infinity();
}

void MetricsRecorder::OnPlan(const planner::Plan& plan, double t, double true_speed) {
  plan_ms_.push_back(plan.stats.solve_ms);
  ++m_.cycles;
  m_.fallbacks += plan.status == planner::PlanStatus::kFallback;
  m_.emergencies += plan.status == planner::PlanStatus::kEmergency;
  // a decision counts while there is one to delay: two or more futures planned (a dropped
  // one is decided already) and their reveal still ahead (at reveal step 0 the futures are
  // told apart now, so t_d = 0 is no choice of the planner's)
  const auto planned = std::count_if(plan.branches.begin(), plan.branches.end(),
                                     [](const planner::PlanBranch& b) { return !b.dropped; });
  if (plan.planner == planner::PlannerKind::kMulti && planned > 1 &&
      plan.status == planner::PlanStatus::kOk && plan.stats.reveal_step > 0) {
    m_.min_decision_time_s = std::min(m_.min_decision_time_s, plan.decision_step * plan.horizon.dt);
  }
  speeds_at_plans_.push_back(true_speed);
  plan_times_.push_back(t);
}

void MetricsRecorder::OnStep(const StepReport& rep, const Traffic& traffic) {
  touching_.resize(rep.first_contact.size(), false);
  innocent_.resize(rep.first_contact.size(), false);
  hit_at_fault_.resize(rep.first_contact.size(), false);
  // a contact that begins while one not of the ego's fault lasts is that one's doing: the ego
  // shoved into the car ahead by the one behind
  const bool shoved = std::any_of(innocent_.begin(), innocent_.end(), [](bool b) { return b; });
  for (size_t i = 0; i < rep.min_clearance.size(); ++i) {
    m_.min_clearance_m = std::min(m_.min_clearance_m, rep.min_clearance[i]);
    if (rep.first_contact[i]) {
      m_.collided = true;
      if (!m_.first_collision_s || *rep.first_contact[i] < *m_.first_collision_s) {
        m_.first_collision_s = *rep.first_contact[i];
      }
      // whose fault: judged where the contact begins, before its impulse changes the speeds
      if (!touching_[i]) {
        innocent_[i] =
            shoved || ClassifyContact(traffic.ego, traffic.agents.at(i)) != ContactKind::kAtFault;
      }
      if (!touching_[i] && !innocent_[i]) {
        m_.at_fault_collided = true;
        m_.at_fault_collisions += !hit_at_fault_[i];
        hit_at_fault_[i] = true;
        if (!m_.first_at_fault_collision_s ||
            *rep.first_contact[i] < *m_.first_at_fault_collision_s) {
          m_.first_at_fault_collision_s = *rep.first_contact[i];
        }
      }
    }
    touching_[i] = rep.first_contact[i].has_value();
    innocent_[i] = innocent_[i] && touching_[i];
  }
}

void MetricsRecorder::OnTick(double true_speed, const Traffic& traffic) {
  m_.min_speed_mps = std::min(m_.min_speed_mps, true_speed);
  for (const MovingBox& agent : traffic.agents) {
    const std::optional<double> ttc = TimeToCollision(traffic.ego, agent, kTimeToCollisionHorizonS);
    if (ttc && (!m_.min_time_to_collision_s || *ttc < *m_.min_time_to_collision_s)) {
      m_.min_time_to_collision_s = ttc;
    }
  }
}

void MetricsRecorder::OnGoal(double t) {
  m_.reached_goal = true;
  m_.time_to_goal_s = t;
}

void MetricsRecorder::OnLinkLost(const std::string& reason) { m_.link_lost = reason; }

RunMetrics MetricsRecorder::Finish(double progress_m, double sim_time_s, double horizon_s,
                                   std::string solver, double wall_time_s) {
  RunMetrics m = m_;
  m.progress_m = progress_m;
  m.sim_time_s = sim_time_s;
  if (!std::isfinite(m.min_speed_mps)) m.min_speed_mps = 0.0;
  if (!std::isfinite(m.min_decision_time_s)) m.min_decision_time_s = horizon_s;
  const std::vector<double>& v = speeds_at_plans_;
  for (size_t k = 1; k < v.size(); ++k) {
    const double decel = (v[k - 1] - v[k]) * plan_rate_hz_;
    m.max_decel_mps2 = std::max(m.max_decel_mps2, decel);
    // braking: the intervals that end before the first contact (the impact is not braking)
    if (!m.first_collision_s || plan_times_[k] < *m.first_collision_s) {
      m.max_brake_decel_mps2 = std::max(m.max_brake_decel_mps2, decel);
    }
  }
  double jerk2 = 0.0;
  int nj = 0;
  for (size_t k = 2; k < v.size(); ++k) {
    const double j = (v[k] - 2 * v[k - 1] + v[k - 2]) * plan_rate_hz_ * plan_rate_hz_;
    jerk2 += j * j;
    ++nj;
  }
  m.rms_jerk_mps3 = nj > 0 ? std::sqrt(jerk2 / nj) : 0.0;
  m.plan_ms = Summarize(plan_ms_);
  m.solver = std::move(solver);
  m.wall_time_s = wall_time_s;
  return m;
}

}  // namespace ddp::twin
