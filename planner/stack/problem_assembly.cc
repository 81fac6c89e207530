#include "planner/stack/problem_assembly.h"

#include <stdexcept>
#include <utility>

namespace ddp::planner {

HypothesisObstacles PredictObstacles(const std::vector<AgentBelief>& beliefs,
                                     const std::vector<Footprint>& agent_footprints,
                                     const std::vector<double>& agent_margins,
                                     const Path& ego_path, const Footprint& ego_footprint,
                                     double now, const Horizon& horizon) {
  if (agent_footprints.size() != beliefs.size() || agent_margins.size() != beliefs.size()) {
    throw std::invalid_argument("PredictObstacles: one footprint and one margin per agent");
  }
  HypothesisObstacles obs(beliefs.size());
  for (size_t i = 0; i < beliefs.size(); ++i) {
    // every hypothesis (watchers draw them all) and the catch-all, which has obstacles only
    // while it is in force
    for (int f = 0; f < beliefs[i].FutureCount(); ++f) {
      const bool catch_all = f == beliefs[i].FutureCount() - 1;
      if (catch_all && !beliefs[i].catch_all()) {
        obs[i].emplace_back();
        continue;
      }
      obs[i].push_back(ObstaclesFromBand(ego_path, ego_footprint,
                                         beliefs[i].Band(f, now, horizon), agent_footprints[i],
                                         agent_margins[i], beliefs[i].agent()));
    }
  }
  return obs;
}

PlanningProblem AssembleProblem(const ProblemFrame& frame, const std::vector<AgentBelief>& beliefs,
                                const HypothesisObstacles& obstacles, double now) {
  PlanningProblem problem;
  problem.horizon = frame.horizon;
  problem.ego = frame.ego;
  problem.limits = frame.limits;
  problem.weights = frame.weights;
  problem.planner = frame.planner;
  problem.decision.mode = DecisionConfig::Mode::kSearch;
  problem.decision.reveal_time = JointRevealTime(beliefs, now, frame.horizon);
  for (const JointFuture& jf : JointFutures(beliefs)) {
    Future f{jf.name, jf.probability, {}};
    for (size_t i = 0; i < beliefs.size(); ++i) {
      const std::vector<StObstacle>& o = obstacles[i][jf.hypotheses[i]];
      f.obstacles.insert(f.obstacles.end(), o.begin(), o.end());
    }
    problem.futures.push_back(std::move(f));
  }
  // probabilities are products of posteriors: renormalise against rounding
  double total = 0.0;
  for (const Future& f : problem.futures) total += f.probability;
  for (Future& f : problem.futures) f.probability /= total;
  return problem;
}

}  // namespace ddp::planner
