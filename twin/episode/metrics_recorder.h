#pragma once

/// @file
/// Collects an episode's RunMetrics (FORMATS.md §4) from what the loop sees: the physics'
/// contact and clearance reports, the true ego speed, and each planning cycle's plan. Safety
/// and comfort are measured on the physics' truth, never on the stack's estimate.

#include <string>
#include <vector>

#include "planner/core/plan.h"
#include "twin/episode/collision_geometry.h"
#include "twin/episode/run_metrics.h"
#include "twin/world/world.h"

namespace ddp::twin {

class MetricsRecorder final {
 public:
  /// `plan_rate_hz` converts the 10 Hz speed samples into decelerations and jerks.
  MetricsRecorder(RunMetrics identity, double plan_rate_hz);

  /// After the planning cycle at sim time t: its plan and the true speed then.
  void OnPlan(const planner::Plan& plan, double t, double true_speed);
  /// After each physics step, with the traffic then: a contact that begins in the step (an
  /// agent touching that did not in the previous report) is classified on it (ClassifyContact),
  /// so each report should be one step's. One that begins while a contact not of the ego's
  /// fault lasts is not its fault either (a shove into the agent ahead).
  void OnStep(const StepReport& report, const Traffic& traffic);
  /// After each tracking tick, with the true ego speed and the traffic then (its
  /// time-to-collision).
  void OnTick(double true_speed, const Traffic& traffic);
  /// The goal was reached at sim time t.
  void OnGoal(double t);
  /// The link to the car was lost (the run ends).
  void OnLinkLost(const std::string& reason);

  /// The finished metrics; `horizon_s` is what min_decision_time_s reads when no uncertain
  /// cycle locked a trunk.
  RunMetrics Finish(double progress_m, double sim_time_s, double horizon_s, std::string solver,
                    double wall_time_s);

 private:
  RunMetrics m_;
  double plan_rate_hz_;
  std::vector<double> plan_ms_;
  std::vector<double> speeds_at_plans_;
  std::vector<double> plan_times_;
  std::vector<bool> touching_;      // per agent: in contact in the last report
  std::vector<bool> innocent_;      // per agent: in a contact that is not the ego's fault
  std::vector<bool> hit_at_fault_;  // per agent: touched at fault at least once
};

}  // namespace ddp::twin
