#pragma once

/// @file
/// From beliefs to one planning problem (paper §III): each agent's hypotheses become ST
/// obstacles on the ego path, the agents' hypotheses multiply into joint futures (each with
/// the union of its agents' obstacles), and the reveal time bounds the decision search.

#include <string>
#include <vector>

#include "planner/core/planning_problem.h"
#include "planner/geometry/footprint.h"
#include "planner/geometry/path.h"
#include "planner/predict/prediction.h"
#include "planner/predict/st_geometry.h"

namespace ddp::planner {

/// ST obstacles of every agent under every future: [agent][future] → obstacles (futures as
/// AgentBelief numbers them: hypotheses, then the catch-all).
using HypothesisObstacles = std::vector<std::vector<std::vector<StObstacle>>>;

/// Predicts every future of every agent (its hypotheses, then the catch-all: empty while not
/// in force) from its last observation to `now` and turns each uncertainty band into
/// obstacles on `ego_path` (ObstaclesFromBand with that agent's margin: a pedestrian and a
/// car need different ones, models/scenarios/README.md).
/// `agent_footprints` and `agent_margins` (m, each >= 0 and finite) are in belief order;
/// throws std::invalid_argument when either is not one per belief.
HypothesisObstacles PredictObstacles(const std::vector<AgentBelief>& beliefs,
                                     const std::vector<Footprint>& agent_footprints,
                                     const std::vector<double>& agent_margins,
                                     const Path& ego_path, const Footprint& ego_footprint,
                                     double now, const Horizon& horizon);

/// What the problem is made of besides the futures.
struct ProblemFrame {
  Horizon horizon;
  EgoState ego;
  Limits limits;
  Weights weights;
  PlannerKind planner = PlannerKind::kMulti;
};

/// The planning problem for this cycle: one Future per joint future (in JointFutures order,
/// obstacles in agent order), probabilities renormalised against the rounding of their
/// products, and search-mode decision with the joint reveal time.
PlanningProblem AssembleProblem(const ProblemFrame& frame, const std::vector<AgentBelief>& beliefs,
                                const HypothesisObstacles& obstacles, double now);

}  // namespace ddp::planner
