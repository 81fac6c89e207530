#include "planner/decide/speed_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "planner/cells/approx_profile.h"
#include "planner/cells/pairing.h"
#include "planner/cells/reachability.h"
#include "planner/cells/trajectory_sides.h"
#include "planner/core/problem_validation.h"
#include "planner/decide/decision_search.h"
#include "planner/decide/ego_frame.h"
#include "planner/decide/fallback_plans.h"
#include "planner/qp/qp_registry.h"
#include "planner/qp/qp_verify.h"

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

// The step the trunk may reach at most (search: nearest the reveal time) or exactly (fixed).
int DecisionStepTarget(const PlanningProblem& p) {
  return p.decision.mode == DecisionConfig::Mode::kSearch
             ? NearestStep(p.decision.reveal_time, p.horizon)
             : NearestStep(p.decision.t_d, p.horizon);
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
  BasinSet set = EnumerateBasins(f, p.horizon, p.ego, p.limits, reach, opts);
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
                                   int d_reveal, const PlannerOptions& opts, QpSolver& solver,
                                   PlanStats* stats) {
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

// The one place a PlanBranch is made.
PlanBranch MakeBranch(const Future& f, double prob, std::vector<Side> decisions,
                      const BranchTrajectory& traj, bool dropped = false) {
  PlanBranch b;
  b.future = f.name;
  b.probability = prob;
  b.input_probability = f.probability;
  b.dropped = dropped;
  b.decisions = std::move(decisions);
  b.trajectory = traj;
  return b;
}

// A branch for future `f` that follows `traj`, its sides classified after the fact.
PlanBranch ClassifiedBranch(const Future& f, double prob, const BranchTrajectory& traj,
                            const PlanningProblem& p, bool dropped = false) {
  return MakeBranch(f, prob, ClassifySides(traj, f, p.horizon, p.limits), traj, dropped);
}

double PlanCost(const planner::Plan& plan, const Weights& w) {
  double c = 0.0;
  for (const PlanBranch& b : plan.branches) c += b.probability * BranchCost(b.trajectory, w);
  return c;
}

// The futures the QP sees: every kept one (multi), the most probable (most_likely), or one
// future with the union of the kept futures' obstacles (conservative).
struct PlannedFutures {
  std::vector<Future> futures;
  std::vector<double> probabilities;
  int most_probable = 0;  // into problem.futures, among the kept
};

PlannedFutures ChoosePlannedFutures(const PlanningProblem& p, const Kept& kept) {
  PlannedFutures out;
  out.most_probable = kept.index.front();
  for (int i : kept.index) {
    if (p.futures[i].probability > p.futures[out.most_probable].probability) out.most_probable = i;
  }
  switch (p.planner) {
    case PlannerKind::kMulti:
      for (size_t k = 0; k < kept.index.size(); ++k) {
        out.futures.push_back(p.futures[kept.index[k]]);
        out.probabilities.push_back(kept.prob[k]);
      }
      break;
    case PlannerKind::kMostLikely:
      out.futures.push_back(p.futures[out.most_probable]);
      out.probabilities.push_back(1.0);
      break;
    case PlannerKind::kConservative: {
      Future merged;
      merged.name = "all";
      for (int i : kept.index) {
        for (const StObstacle& o : p.futures[i].obstacles) merged.obstacles.push_back(o);
      }
      out.futures.push_back(std::move(merged));
      out.probabilities.push_back(1.0);
      break;
    }
  }
  return out;
}

// Position of input future i among the kept ones, or -1 when it was dropped.
int KeptPosition(const Kept& kept, size_t i) {
  const auto it = std::find(kept.index.begin(), kept.index.end(), static_cast<int>(i));
  return it == kept.index.end() ? -1 : static_cast<int>(it - kept.index.begin());
}

// The future a fallback must still serve: the most probable kept one (for conservative, the
// union it plans for), the future the beliefs take as revealed.
const Future& RevealedFuture(const PlanningProblem& p, const PlannedFutures& planned) {
  return p.planner == PlannerKind::kConservative ? planned.futures.front()
                                                 : p.futures[planned.most_probable];
}

// The branches of a solved plan: most_likely's one branch, or one per input future in input
// order (multi: each kept future its own branch; conservative: all share the one trajectory,
// each with the sides of its own obstacles; dropped futures follow the most probable branch).
std::vector<PlanBranch> SolvedBranches(const PlanningProblem& p, const Kept& kept,
                                       const PlannedFutures& planned,
                                       const std::vector<FutureBasins>& fb, const Candidate& best) {
  const std::vector<BranchTrajectory>& traj = best.result.solution.branches;
  auto decisions_of = [&](size_t k) { return fb[k].basins[best.combination[k]].decisions; };
  std::vector<PlanBranch> branches;
  if (p.planner == PlannerKind::kMostLikely) {
    branches.push_back(MakeBranch(p.futures[planned.most_probable], 1.0, decisions_of(0), traj[0]));
    return branches;
  }
  std::vector<size_t> offset;  // position of each kept future's obstacles in "merged"
  size_t acc = 0;
  for (int i : kept.index) {
    offset.push_back(acc);
    acc += p.futures[i].obstacles.size();
  }
  const int best_kept = KeptPosition(kept, planned.most_probable);
  for (size_t i = 0; i < p.futures.size(); ++i) {
    const int k = KeptPosition(kept, i);
    if (k < 0) {
      const size_t src = p.planner == PlannerKind::kMulti ? best_kept : 0;
      branches.push_back(ClassifiedBranch(p.futures[i], 0.0, traj[src], p, true));
    } else if (p.planner == PlannerKind::kMulti) {
      branches.push_back(MakeBranch(p.futures[i], kept.prob[k], decisions_of(k), traj[k]));
    } else {
      const std::vector<Side> all = decisions_of(0);
      std::vector<Side> own(all.begin() + offset[k],
                            all.begin() + offset[k] + p.futures[i].obstacles.size());
      branches.push_back(MakeBranch(p.futures[i], kept.prob[k], std::move(own), traj[0]));
    }
  }
  return branches;
}

// The branches of a plan that drives one trajectory whatever happens (fallback, emergency):
// the sides are classified after the fact.
std::vector<PlanBranch> SharedBranches(const PlanningProblem& p, const Kept& kept,
                                       const PlannedFutures& planned,
                                       const BranchTrajectory& traj) {
  std::vector<PlanBranch> branches;
  if (p.planner == PlannerKind::kMostLikely) {
    branches.push_back(ClassifiedBranch(p.futures[planned.most_probable], 1.0, traj, p));
    return branches;
  }
  for (size_t i = 0; i < p.futures.size(); ++i) {
    const int k = KeptPosition(kept, i);
    branches.push_back(ClassifiedBranch(p.futures[i], k < 0 ? 0.0 : kept.prob[k], traj, p, k < 0));
  }
  return branches;
}

}  // namespace

SpeedPlanner::SpeedPlanner(PlannerOptions options)
    : options_(std::move(options)), solver_(MakeQpSolver(options_.solver)) {
  options_.solver = solver_->name();
}

SpeedPlanner::SpeedPlanner(PlannerOptions options, std::unique_ptr<QpSolver> solver)
    : options_(std::move(options)), solver_(std::move(solver)) {
  options_.solver = solver_->name();
}

void SpeedPlanner::Reset() {
  previous_.reset();
  failsafe_.reset();
  consecutive_fallbacks_ = 0;
}

Plan SpeedPlanner::MakePlan(const PlanningProblem& problem) { return Make(problem, nullptr); }

Plan SpeedPlanner::MakePlan(const PlanningProblem& problem, const FailsafeRequest& failsafe) {
  return Make(problem, &failsafe);
}

std::optional<BranchTrajectory> SpeedPlanner::PreviousFailsafe(const PlanningProblem& p,
                                                               const OccupancySet& set) const {
  if (!failsafe_ || failsafe_->s.size() != p.horizon.steps + 1) return std::nullopt;
  BranchTrajectory shifted = ShiftOneStep(*failsafe_, p.horizon, p.limits);
  if (!set.Avoids(shifted)) return std::nullopt;
  return shifted;
}

Plan SpeedPlanner::Make(const PlanningProblem& problem, const FailsafeRequest* failsafe) {
  ValidateProblem(problem);  // the same check as `plan` and the twin: throws ValidationError
  const auto t_start = std::chrono::steady_clock::now();
  // solved with the ego at s = 0 (ego_frame.h); the fallbacks and the stop are made on the
  // path (the previous plan is kept there), checked against the revealed future in the frame
  const EgoFrame frame(problem);
  const PlanningProblem& p = frame.problem();
  planner::Plan plan;
  plan.planner = p.planner;
  plan.horizon = p.horizon;
  plan.stats.solver = solver_->name();
  plan.stats.reveal_step = DecisionStepTarget(p);
  const Kept kept = ApplyFloor(p, options_.probability_floor, &plan.stats);
  const PlannedFutures planned = ChoosePlannedFutures(p, kept);

  // basins per planned future, then the best pairing with its decision step
  const ReachEnvelope reach = ComputeReachEnvelope(p.horizon, p.ego, p.limits);
  std::vector<FutureBasins> fb;
  for (const Future& f : planned.futures) {
    fb.push_back(BasinsOf(f, p, reach, options_.basins, &plan.stats));
  }
  const std::optional<Candidate> best = SolveBest(
      fb, planned.probabilities, p, plan.stats.reveal_step, options_, *solver_, &plan.stats);
  if (best) {
    plan.status = PlanStatus::kOk;
    plan.decision_step = planned.futures.size() == 1 ? p.horizon.steps : best->result.decision_step;
    plan.branches = SolvedBranches(p, kept, planned, fb, *best);
    frame.ToPath(&plan.branches);
    consecutive_fallbacks_ = 0;
  } else if (p.ego.v <= options_.rest_speed && p.ego.a <= options_.rest_accel) {
    // at rest and moving is infeasible: holding still is the plan (the car cannot reverse,
    // and standing is what braking would end in), a valid `ok` plan rather than a fallback
    // or an emergency; its sides are classified after the fact
    plan.status = PlanStatus::kOk;
    plan.stats.rest_wait = true;
    plan.decision_step = p.horizon.steps;
    plan.branches =
        SharedBranches(problem, kept, planned, EmergencyStop(problem.ego, p.horizon, p.limits));
    consecutive_fallbacks_ = 0;
  } else {
    plan.decision_step = p.horizon.steps;
    const BranchTrajectory traj =
        FallbackTrajectory(problem, RevealedFuture(p, planned), frame, &plan.status);
    plan.branches = SharedBranches(problem, kept, planned, traj);
  }
  if (failsafe) {
    // on the path, as the plan's branches are now
    const OccupancySet set(failsafe->occupancy, problem.horizon, problem.limits);
    std::optional<Failsafe> verified;
    if (plan.stats.rest_wait) {
      plan.stats.failsafe = "rest";
      failsafe_.reset();  // standing is the stop; a stored one would start where the car is not
    } else if (plan.status == PlanStatus::kOk) {
      verified =
          FindFailsafe(plan, BranchToFollow(plan), failsafe->committed_steps, set, problem.limits);
    }
    if (verified) {
      plan.stats.failsafe = "verified";
      plan.stats.failsafe_branch = verified->branch;
      plan.stats.failsafe_step = verified->stop_step;
      failsafe_ = std::move(verified->trajectory);
    } else if (!plan.stats.rest_wait) {
      // the plan leaves no stop (or none was feasible): the last verified stop, else brake now
      const std::optional<BranchTrajectory> previous = PreviousFailsafe(problem, set);
      const BranchTrajectory brake = EmergencyStop(problem.ego, p.horizon, p.limits);
      if (previous) {
        plan.status = PlanStatus::kFallback;
        plan.stats.failsafe = "previous";
        plan.decision_step = p.horizon.steps;
        plan.branches = SharedBranches(problem, kept, planned, *previous);
        failsafe_ = previous;
      } else if (set.Avoids(brake)) {
        plan.status = PlanStatus::kEmergency;
        plan.stats.failsafe = "brake";
        plan.decision_step = p.horizon.steps;
        plan.branches = SharedBranches(problem, kept, planned, brake);
        failsafe_ = brake;
      } else {
        // nothing avoids the set: a stop inside an agent's path is no safer than the plan,
        // which serves every future it kept (or is the fallback / emergency already made)
        plan.stats.failsafe = "none";
        failsafe_.reset();
      }
    }
  }
  if (!failsafe) failsafe_.reset();  // a stop kept from another kind of call is stale
  plan.cost = PlanCost(plan, p.weights);
  plan.stats.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  previous_ = plan;
  return plan;
}

BranchTrajectory SpeedPlanner::FallbackTrajectory(const PlanningProblem& p, const Future& revealed,
                                                  const EgoFrame& frame, PlanStatus* status) {
  // after max_consecutive_fallbacks shifts in a row the shifted plan has run out: brake
  const std::optional<BranchTrajectory> backup =
      previous_ && consecutive_fallbacks_ < options_.max_consecutive_fallbacks
          ? ShiftedBackup(*previous_, p, revealed, frame)
          : std::nullopt;
  if (backup) {
    *status = PlanStatus::kFallback;
    ++consecutive_fallbacks_;
    return *backup;
  }
  *status = PlanStatus::kEmergency;
  return EmergencyStop(p.ego, p.horizon, p.limits);
}

}  // namespace ddp::planner
