#include "planner/speed_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "planner/approx_profile.h"
#include "planner/decision_search.h"
#include "planner/fallback_plans.h"
#include "planner/pairing.h"
#include "planner/qp_verify.h"
#include "planner/reachability.h"

namespace ddp::planner {

namespace {

// The futures a plan is made for, after the probability floor.
struct Kept {
  std::vector<int> index;    // into problem.futures
  std::vector<double> prob;  // renormalised
};

Kept ApplyFloor(const PlanningProblem& p, double floor, PlanStats* stats) {
  Kept kept;
  double total = 0.0;
  for (size_t i = 0; i < p.futures.size(); ++i) {
    // a future of probability 0 carries no weight in the cost: never plan for it
    if (p.futures[i].probability > 0 && p.futures[i].probability >= floor) {
      kept.index.push_back(static_cast<int>(i));
      total += p.futures[i].probability;
    } else {
      stats->dropped_futures.push_back(p.futures[i].name);
    }
  }
  if (kept.index.empty()) {
    // every future under the floor: keep the most probable one rather than none
    const auto it = std::max_element(
        p.futures.begin(), p.futures.end(),
        [](const Future& a, const Future& b) { return a.probability < b.probability; });
    const int i = static_cast<int>(it - p.futures.begin());
    kept.index.push_back(i);
    total = p.futures[i].probability;
    stats->dropped_futures.erase(
        std::find(stats->dropped_futures.begin(), stats->dropped_futures.end(), p.futures[i].name));
  }
  for (int i : kept.index) {
    kept.prob.push_back(total > 0 ? p.futures[i].probability / total
                                  : 1.0 / static_cast<double>(kept.index.size()));
  }
  return kept;
}

// Cost of a piecewise-linear profile with finite-difference speed and acceleration: only
// used to rank problems before the QP sees them.
double ApproxCost(const Eigen::VectorXd& s, const Horizon& h, const Weights& w) {
  double c = 0.0;
  double v_prev = std::numeric_limits<double>::quiet_NaN();
  for (int k = 1; k <= h.steps; ++k) {
    const double v = (s[k] - s[k - 1]) / h.dt;
    c += w.w_v * (v - w.v_ref) * (v - w.v_ref);
    if (k > 1) c += w.w_a * std::pow((v - v_prev) / h.dt, 2);
    v_prev = v;
  }
  return c - w.w_s * s[h.steps];
}

int NearestStep(double t, const Horizon& h) {
  // clamp in double first: a reveal time of 3e8 s must mean "beyond the horizon", not overflow
  if (!std::isfinite(t) || t / h.dt >= h.steps) return h.steps;
  return std::clamp(static_cast<int>(std::lround(t / h.dt)), 0, h.steps);
}

// The best solution over a set of futures (each given by its basins), with the shared trunk
// chosen by the decision rule. Candidates rank by decision step (longest delay first: the
// catastrophic assertion of §III makes keeping every future served worth any finite cost),
// then by cost.
struct Candidate {
  std::vector<int> combination;
  DecisionResult result;
};

struct FutureBasins {
  std::vector<Basin> basins;
  std::vector<Eigen::VectorXd> profiles;  // approximate profile per basin (Algorithm 1)
};

FutureBasins BasinsOf(const Future& f, const PlanningProblem& p, const ReachEnvelope& reach,
                      const BasinOptions& opts, PlanStats* stats) {
  BasinSet set = EnumerateBasins(f, p.horizon, p.ego, reach, opts);
  FutureBasins out;
  for (Basin& b : set.basins) {
    Eigen::VectorXd lb, ub;
    ClipToReach(b, reach, &lb, &ub);
    std::optional<ApproxProfile> prof = ApproximateProfile(lb, ub, p.ego.s);
    if (!prof) continue;  // empty once clipped to what the car can reach
    out.basins.push_back(std::move(b));
    out.profiles.push_back(std::move(prof->s));
  }
  stats->basins.push_back(static_cast<int>(out.basins.size()));
  stats->basins_cut.push_back(set.cut);
  return out;
}

std::optional<Candidate> SolveBest(const std::vector<FutureBasins>& fb,
                                   const std::vector<double>& prob, const PlanningProblem& p,
                                   const PlannerOptions& opts, QpSolver& solver, PlanStats* stats) {
  for (const FutureBasins& f : fb) {
    if (f.basins.empty()) return std::nullopt;  // a future nothing can serve
  }
  std::vector<BasinCombination> combos;
  if (opts.pairing == PlannerOptions::Pairing::kExhaustive) {
    std::vector<int> counts;
    for (const FutureBasins& f : fb) counts.push_back(static_cast<int>(f.basins.size()));
    bool truncated = false;
    combos = AllBasinCombinations(counts, opts.exhaustive_cap, &truncated);
  } else {
    std::vector<std::vector<Eigen::VectorXd>> profiles;
    for (const FutureBasins& f : fb) profiles.push_back(f.profiles);
    combos = PairClosestBasins(profiles);
  }
  stats->problems = static_cast<int>(combos.size());

  // rank by the approximate profiles' cost; only the best max_problems reach the QP
  std::vector<double> approx(combos.size(), 0.0);
  for (size_t c = 0; c < combos.size(); ++c) {
    for (size_t i = 0; i < fb.size(); ++i) {
      approx[c] += prob[i] * ApproxCost(fb[i].profiles[combos[c][i]], p.horizon, p.weights);
    }
  }
  std::vector<size_t> order(combos.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return approx[a] < approx[b]; });
  if (static_cast<int>(order.size()) > opts.max_problems) order.resize(opts.max_problems);

  const bool single = fb.size() == 1;
  const int n = p.horizon.steps;
  const int d_reveal = p.decision.mode == DecisionConfig::Mode::kSearch
                           ? NearestStep(p.decision.reveal_time, p.horizon)
                           : NearestStep(p.decision.t_d, p.horizon);
  auto make_qp = [&](size_t c) {
    MultiFutureQp qp;
    qp.horizon = p.horizon;
    qp.initial = p.ego;
    qp.limits = p.limits;
    qp.weights = p.weights;
    for (size_t i = 0; i < fb.size(); ++i) {
      const Basin& b = fb[i].basins[combos[c][i]];
      qp.branches.push_back({prob[i], b.lb, b.ub});
    }
    return qp;
  };
  std::optional<Candidate> best;
  auto consider = [&best](const BasinCombination& combo, DecisionResult r) {
    if (!r.feasible) return;
    const bool better = !best || r.decision_step > best->result.decision_step ||
                        (r.decision_step == best->result.decision_step &&
                         r.solution.cost < best->result.solution.cost);
    if (better) best = Candidate{combo, std::move(r)};
  };
  const bool search = !single && p.decision.mode == DecisionConfig::Mode::kSearch;
  // Pass 1: every problem at its fixed step (search mode: the reveal step). In search mode a
  // problem feasible there cannot be beaten on delay, so pass 2 runs only if none is.
  std::vector<bool> open(order.size(), false);
  for (size_t o = 0; o < order.size(); ++o) {
    const size_t c = order[o];
    DecisionResult r = FixedDecisionStep(solver, make_qp(c), single ? n : d_reveal);
    ++stats->problems_solved;
    stats->qp_solves += r.qp_solves;
    open[o] = search && !r.feasible && d_reveal > 0;
    consider(combos[c], std::move(r));
  }
  if (search && !best) {
    // Pass 2: the largest feasible d below the reveal step, per problem; a problem must at
    // least match the best delay so far to compete (two solves when it cannot)
    for (size_t o = 0; o < order.size(); ++o) {
      if (!open[o]) continue;
      const size_t c = order[o];
      const int d_min = best ? best->result.decision_step : 0;
      DecisionResult r = SearchDecisionStep(solver, make_qp(c), d_min, d_reveal - 1);
      stats->qp_solves += r.qp_solves;
      consider(combos[c], std::move(r));
    }
  }
  return best;
}

// A branch for future `f` that follows `traj`, its sides classified after the fact.
PlanBranch ClassifiedBranch(const Future& f, double prob, const BranchTrajectory& traj,
                            const Horizon& h) {
  PlanBranch b;
  b.future = f.name;
  b.probability = prob;
  b.input_probability = f.probability;
  b.trajectory = traj;
  b.decisions = ClassifySides(traj, f, h);
  return b;
}

double PlanCost(const planner::Plan& plan, const Weights& w) {
  double c = 0.0;
  for (const PlanBranch& b : plan.branches) c += b.probability * BranchCost(b.trajectory, w);
  return c;
}

}  // namespace

std::vector<Side> ClassifySides(const BranchTrajectory& trajectory, const Future& future,
                                const Horizon& horizon) {
  constexpr double kTol = 1e-4;  // interfaces.md §2 tolerance
  std::vector<Side> sides;
  for (const StObstacle& o : future.obstacles) {
    const ObstacleSteps os = SampleObstacle(o, horizon);
    bool before = true, after = true;
    for (size_t i = 0; i < os.steps.size(); ++i) {
      const double s = trajectory.s[os.steps[i]];
      before = before && s >= os.intervals[i].hi - kTol;
      after = after && s <= os.intervals[i].lo + kTol;
    }
    sides.push_back(after ? Side::kAfter : before ? Side::kBefore : Side::kNone);
  }
  return sides;
}

SpeedPlanner::SpeedPlanner(PlannerOptions options)
    : options_(std::move(options)),
      solver_(MakeQpSolver(options_.solver.empty() ? QpSolverNames().front() : options_.solver)) {}

SpeedPlanner::SpeedPlanner(PlannerOptions options, std::unique_ptr<QpSolver> solver)
    : options_(std::move(options)), solver_(std::move(solver)) {
  options_.solver = solver_->name();
}

void SpeedPlanner::Reset() {
  previous_.reset();
  consecutive_fallbacks_ = 0;
}

Plan SpeedPlanner::MakePlan(const PlanningProblem& p) {
  const auto t_start = std::chrono::steady_clock::now();
  planner::Plan plan;
  plan.planner = p.planner;
  plan.horizon = p.horizon;
  plan.stats.solver = solver_->name();
  plan.stats.reveal_step = p.decision.mode == DecisionConfig::Mode::kSearch
                               ? NearestStep(p.decision.reveal_time, p.horizon)
                               : NearestStep(p.decision.t_d, p.horizon);
  const Kept kept = ApplyFloor(p, options_.probability_floor, &plan.stats);
  const ReachEnvelope reach = ComputeReachEnvelope(p.horizon, p.ego, p.limits);
  const int n = p.horizon.steps;

  // which futures are planned for, and as what
  std::vector<Future> planned;  // the futures the QP sees (one merged for conservative)
  std::vector<double> planned_p;
  int most_probable = kept.index.front();
  for (int i : kept.index) {
    if (p.futures[i].probability > p.futures[most_probable].probability) most_probable = i;
  }
  switch (p.planner) {
    case PlannerKind::kMulti:
      for (size_t k = 0; k < kept.index.size(); ++k) {
        planned.push_back(p.futures[kept.index[k]]);
        planned_p.push_back(kept.prob[k]);
      }
      break;
    case PlannerKind::kMostLikely:
      planned.push_back(p.futures[most_probable]);
      planned_p.push_back(1.0);
      break;
    case PlannerKind::kConservative: {
      Future merged;
      merged.name = "all";
      for (int i : kept.index) {
        for (const StObstacle& o : p.futures[i].obstacles) merged.obstacles.push_back(o);
      }
      planned.push_back(std::move(merged));
      planned_p.push_back(1.0);
      break;
    }
  }

  std::vector<FutureBasins> fb;
  for (const Future& f : planned) {
    fb.push_back(BasinsOf(f, p, reach, options_.basins, &plan.stats));
  }
  std::optional<Candidate> best = SolveBest(fb, planned_p, p, options_, *solver_, &plan.stats);

  if (best) {
    plan.status = PlanStatus::kOk;
    plan.decision_step = planned.size() == 1 ? n : best->result.decision_step;
    const std::vector<BranchTrajectory>& traj = best->result.solution.branches;
    if (p.planner == PlannerKind::kMostLikely) {
      PlanBranch b;
      b.future = p.futures[most_probable].name;
      b.probability = 1.0;
      b.input_probability = p.futures[most_probable].probability;
      b.decisions = fb[0].basins[best->combination[0]].decisions;
      b.trajectory = traj[0];
      plan.branches.push_back(std::move(b));
    } else {
      // one branch per input future, in input order
      std::vector<size_t> offset;  // position of each kept future's obstacles in "merged"
      size_t acc = 0;
      for (int i : kept.index) {
        offset.push_back(acc);
        acc += p.futures[i].obstacles.size();
      }
      const int best_kept = static_cast<int>(
          std::find(kept.index.begin(), kept.index.end(), most_probable) - kept.index.begin());
      for (size_t i = 0; i < p.futures.size(); ++i) {
        const auto it = std::find(kept.index.begin(), kept.index.end(), static_cast<int>(i));
        if (it == kept.index.end()) {
          const size_t src = p.planner == PlannerKind::kMulti ? best_kept : 0;
          PlanBranch b = ClassifiedBranch(p.futures[i], 0.0, traj[src], p.horizon);
          b.dropped = true;
          plan.branches.push_back(std::move(b));
          continue;
        }
        const size_t k = it - kept.index.begin();
        PlanBranch b;
        b.future = p.futures[i].name;
        b.probability = kept.prob[k];
        b.input_probability = p.futures[i].probability;
        if (p.planner == PlannerKind::kMulti) {
          b.decisions = fb[k].basins[best->combination[k]].decisions;
          b.trajectory = traj[k];
        } else {
          const std::vector<Side>& all = fb[0].basins[best->combination[0]].decisions;
          b.decisions.assign(all.begin() + offset[k],
                             all.begin() + offset[k] + p.futures[i].obstacles.size());
          b.trajectory = traj[0];
        }
        plan.branches.push_back(std::move(b));
      }
    }
    consecutive_fallbacks_ = 0;
  } else {
    // nothing feasible: the previous plan's most probable branch shifted, else brake
    const bool can_shift = previous_ && previous_->status != PlanStatus::kEmergency &&
                           previous_->horizon.steps == n && previous_->horizon.dt == p.horizon.dt &&
                           consecutive_fallbacks_ < options_.max_consecutive_fallbacks;
    BranchTrajectory traj;
    if (can_shift) {
      const PlanBranch* src = &previous_->branches.front();
      for (const PlanBranch& b : previous_->branches) {
        if (!b.dropped && b.probability > src->probability) src = &b;
      }
      traj = ShiftOneStep(src->trajectory, p.horizon, p.limits);
      plan.status = PlanStatus::kFallback;
      ++consecutive_fallbacks_;
    } else {
      traj = EmergencyStop(p.ego, p.horizon, p.limits);
      plan.status = PlanStatus::kEmergency;
    }
    plan.decision_step = n;
    if (p.planner == PlannerKind::kMostLikely) {
      plan.branches.push_back(ClassifiedBranch(p.futures[most_probable], 1.0, traj, p.horizon));
    } else {
      for (size_t i = 0; i < p.futures.size(); ++i) {
        const auto it = std::find(kept.index.begin(), kept.index.end(), static_cast<int>(i));
        const double prob = it == kept.index.end() ? 0.0 : kept.prob[it - kept.index.begin()];
        PlanBranch b = ClassifiedBranch(p.futures[i], prob, traj, p.horizon);
        b.dropped = it == kept.index.end();
        plan.branches.push_back(std::move(b));
      }
    }
  }
  plan.cost = PlanCost(plan, p.weights);
  plan.stats.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  previous_ = plan;
  return plan;
}

}  // namespace ddp::planner
