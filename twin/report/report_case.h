#pragma once

/// @file
/// The runs of `twin report`: every scenario × truth × seed × perturbation, each with the
/// three planners, run as episodes with hooks that record what the claims need beyond the
/// run metrics (the ego's true speed when the futures were told apart) and, for the plots,
/// the speed over time and the last plan before the reveal (its ST obstacles and branches).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/planning_problem.h"
#include "planner/core/st_obstacle.h"
#include "twin/report/report_run.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// One run of the report.
struct ReportCase {
  Scenario scenario;  ///< its truth set
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
  int seed_index = 0;
  std::uint64_t seed = 0;  ///< the scenario's seed (0 if none) + seed_index
  Perturbation perturbation;
  bool trace = false;  ///< record the speed trace and the ST snapshot (for the plots)
  size_t group = 0;    ///< index of its (scenario, truth, seed, perturbation) group
  std::string id;      ///< its run id (twin/sweep/run_id.h; AssignReportIds)
};

/// The unperturbed cases, then each perturbation's; within each: scenarios and truths in
/// the sweep's order (twin/sweep/sweep.h), seeds 0..seeds−1, planners multi, most_likely,
/// conservative (planner::kAllPlanners). Traces for seed 0 of the unperturbed cases.
std::vector<ReportCase> EnumerateReport(const std::vector<Scenario>& scenarios, int seeds,
                                        const std::vector<Perturbation>& perturbations);

/// The groups g with g mod n = shard, whole (a group's three planners stay together, so a
/// shard's report can still pair them).
std::vector<ReportCase> ShardReport(std::vector<ReportCase> cases, int shard, int n);

/// The last plan before the reveal, in its own frame (t from the plan, s from the car).
struct StSnapshot {
  double t = 0.0;  ///< run time of the plan
  double dt = 0.1;
  int decision_step = 0;
  struct FutureBands {
    std::string name;
    double probability = 0.0;
    std::vector<std::vector<planner::BandSample>> obstacles;
  };
  std::vector<FutureBands> futures;
  struct Branch {
    std::string future;
    std::vector<double> s;
  };
  std::vector<Branch> branches;
};

/// What one case produced.
struct CaseResult {
  ReportRun run;
  std::vector<std::pair<double, double>> speed;  ///< (t, true ego speed) at 50 Hz, if traced
  std::optional<StSnapshot> st;                  ///< if traced and the run had a reveal
};

nlohmann::json ToJson(const CaseResult& r);
CaseResult CaseResultFromJson(const nlohmann::json& j);

/// Runs the case's episode (throws what RunEpisode throws).
CaseResult RunReportCase(const ReportCase& c, const std::filesystem::path& models_dir,
                         const std::string& solver);

}  // namespace ddp::twin
