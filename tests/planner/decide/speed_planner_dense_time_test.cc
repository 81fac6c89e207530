// Issue #9's property: the planned trajectories are safe in continuous time, not only at the
// dt samples. Every ok plan of random problems is evaluated at 1 ms (the cubic of each
// constant-jerk step) and checked (1) against its obstacles' bands on the side it declares,
// and (2) for problems built from agents' continuous motion through st_geometry, against the
// agents themselves: the ego footprint never overlaps an agent's footprint inflated by the
// margin. The overlap test below is the test's own (separating axes written from scratch);
// only the footprints and the path come from the planner.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "planner/decide/speed_planner.h"
#include "planner/geometry/agent_motion.h"
#include "planner/geometry/path.h"
#include "planner/predict/st_geometry.h"

namespace ddp::planner {
namespace {

constexpr double kDenseDt = 1e-3;  // the check's clock: 1 ms
constexpr double kTol = 1e-4;      // FORMATS.md §2 tolerance (m)

// s of a branch at time t: the cubic of the step's constant jerk (FORMATS.md §2)
double SAt(const BranchTrajectory& b, double dt, double t) {
  const int n = static_cast<int>(b.j.size());
  const int k = std::clamp(static_cast<int>(std::floor(t / dt)), 0, n - 1);
  const double tau = t - k * dt;
  return b.s[k] + b.v[k] * tau + b.a[k] * tau * tau / 2 + b.j[k] * tau * tau * tau / 6;
}

// the band at t, written from FORMATS.md §1 (linear between samples, absent outside)
std::optional<std::pair<double, double>> BandAt(const StObstacle& o, double t) {
  const auto& s = o.samples;
  if (t < s.front().t || t > s.back().t) return std::nullopt;
  if (s.size() == 1) return std::make_pair(s[0].s_lo, s[0].s_hi);
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    if (t <= s[i + 1].t) {
      const double w = (t - s[i].t) / (s[i + 1].t - s[i].t);
      return std::make_pair(s[i].s_lo + w * (s[i + 1].s_lo - s[i].s_lo),
                            s[i].s_hi + w * (s[i + 1].s_hi - s[i].s_hi));
    }
  }
  return std::make_pair(s.back().s_lo, s.back().s_hi);
}

// the future each branch of a plan was planned for (most_likely: the most probable one)
const Future& FutureOf(const PlanningProblem& p, const PlanBranch& b) {
  for (const Future& f : p.futures) {
    if (f.name == b.future) return f;
  }
  ADD_FAILURE() << "no future " << b.future;
  return p.futures.front();
}

// The plans the property is about: solved ones (rest waits and emergencies promise no side).
bool Checked(const Plan& plan) { return plan.status == PlanStatus::kOk && !plan.stats.rest_wait; }

// Worst violation (m) of the declared sides over [0, T] at 1 ms; 0 when none.
double WorstSideViolation(const PlanningProblem& p, const Plan& plan) {
  double worst = 0.0;
  const double horizon_t = p.horizon.steps * p.horizon.dt;
  for (const PlanBranch& b : plan.branches) {
    if (b.dropped) continue;
    const Future& f = FutureOf(p, b);
    for (size_t i = 0; i < f.obstacles.size(); ++i) {
      const int n = static_cast<int>(std::floor(horizon_t / kDenseDt + 1e-9));
      for (int m = 0; m <= n; ++m) {
        const double t = m * kDenseDt;
        const auto band = BandAt(f.obstacles[i], t);
        if (!band) continue;
        const double s = SAt(b.trajectory, p.horizon.dt, t);
        if (b.decisions[i] == Side::kBefore) worst = std::max(worst, band->second - s);
        if (b.decisions[i] == Side::kAfter) worst = std::max(worst, s - band->first);
        if (b.decisions[i] == Side::kNone) worst = std::max(worst, 1.0);  // never in ok plans
      }
    }
  }
  return worst;
}

// --- (1) random ST problems ---

Future RandomFuture(std::mt19937& rng, const std::string& name, double prob) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Future f{name, prob, {}};
  const int k = static_cast<int>(u(rng) * 4);
  for (int o = 0; o < k; ++o) {
    // times and arc lengths off the step grid: what falls between the samples matters
    const double t0 = u(rng) * 4, s0 = 1 + u(rng) * 10;
    if (u(rng) < 0.4) {
      f.obstacles.push_back(StObstacle::Rectangle(
          "r" + std::to_string(o), t0, t0 + 0.05 + u(rng) * 2, s0, s0 + 0.3 + u(rng) * 2));
    } else {
      // a band moving along the path (an agent along or against the ego's lane)
      StObstacle band{"b" + std::to_string(o), {}};
      const double v = 3 * u(rng) - 1.5, len = 0.3 + u(rng);
      const int samples = 2 + static_cast<int>(u(rng) * 4);
      double t = t0;
      for (int i = 0; i < samples; ++i) {
        band.samples.push_back({t, s0 + v * (t - t0), s0 + v * (t - t0) + len});
        t += 0.07 + 0.6 * u(rng);
      }
      f.obstacles.push_back(std::move(band));
    }
  }
  return f;
}

PlanningProblem RandomProblem(std::mt19937& rng, int c) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PlanningProblem p;
  p.horizon = {0.1, 50};
  p.ego = {0.0, 0.3 + 2.5 * u(rng), -1.0 + 2.0 * u(rng)};
  const PlannerKind kinds[] = {PlannerKind::kMulti, PlannerKind::kMulti, PlannerKind::kMostLikely,
                               PlannerKind::kConservative};
  p.planner = kinds[c % 4];
  p.decision.mode = DecisionConfig::Mode::kSearch;
  p.decision.reveal_time = 0.3 + 2 * u(rng);
  const int m = 1 + static_cast<int>(u(rng) * 3);
  double rest = 1.0;
  for (int i = 0; i < m; ++i) {
    const double prob = i == m - 1 ? rest : rest * (0.2 + 0.6 * u(rng));
    rest -= prob;
    p.futures.push_back(RandomFuture(rng, "f" + std::to_string(i), prob));
  }
  return p;
}

TEST(SpeedPlannerDenseTimeTest, RandomProblemsHoldTheirSidesBetweenTheSamples) {
  std::mt19937 rng(909);
  SpeedPlanner planner;
  int checked = 0;
  for (int c = 0; c < 200; ++c) {
    const PlanningProblem p = RandomProblem(rng, c);
    planner.Reset();
    const Plan plan = planner.MakePlan(p);
    if (!Checked(plan)) continue;
    ++checked;
    const double worst = WorstSideViolation(p, plan);
    ASSERT_LE(worst, kTol) << "case " << c;
  }
  EXPECT_GT(checked, 100);
}

// --- (2) problems from agents' continuous motion ---

// a rectangle: centre, unit heading u, half extents along u and across it
struct Box {
  Eigen::Vector2d c;
  Eigen::Vector2d u;
  double hl, hw;
};

Box MakeBox(const Eigen::Vector2d& ref, double heading, double offset, double hl, double hw) {
  const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
  return {ref + offset * u, u, hl, hw};
}

Box EgoBox(const Path& path, const Footprint& f, double s) {
  return MakeBox(path.PointAt(s), path.HeadingAt(s), f.center_offset, f.length / 2, f.width / 2);
}

Box AgentBox(const Pose2& pose, const Footprint& f, double margin) {
  return MakeBox({pose.x, pose.y}, pose.heading, f.center_offset, f.length / 2 + margin,
                 f.width / 2 + margin);
}

// Depth of overlap of two rectangles (m): the smallest overlap of their projections over the
// four edge normals; ≤ 0 when they are apart (or only touch).
double OverlapDepth(const Box& a, const Box& b) {
  auto radius = [](const Box& r, const Eigen::Vector2d& ax) {
    return r.hl * std::abs(r.u.dot(ax)) + r.hw * std::abs(r.u.x() * ax.y() - r.u.y() * ax.x());
  };
  // far apart: the circles around the rectangles do not meet (a lower bound on the gap)
  const double dist = (a.c - b.c).norm();
  const double circles = std::hypot(a.hl, a.hw) + std::hypot(b.hl, b.hw);
  if (dist > circles) return circles - dist;
  double depth = 1e300;
  for (const Box* axis_box : {&a, &b}) {
    const Eigen::Vector2d& u = axis_box->u;
    for (const Eigen::Vector2d& ax : {u, Eigen::Vector2d(-u.y(), u.x())}) {
      const double gap = std::abs((a.c - b.c).dot(ax));
      depth = std::min(depth, radius(a, ax) + radius(b, ax) - gap);
    }
  }
  return depth;
}

struct Agent {
  std::string name;
  Footprint footprint;
  std::vector<AgentMotion> hypotheses;
  std::vector<double> probability;
};

Path Route(std::vector<Point2> pts) { return Path(std::move(pts)); }

// pedestrians and cars at 1/10 scale, crossing, leading and turning across the ego's lane
Agent RandomAgent(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Footprint ped{0.3, 0.3, 0.0}, car{0.55, 0.3, 0.0};
  const double x = 2.0 + 9.0 * u(rng);
  Agent a;
  a.name = "a" + std::to_string(i);
  switch (static_cast<int>(u(rng) * 4)) {
    case 0: {  // a pedestrian by the kerb who walks on or turns to cross
      a.footprint = ped;
      const double v = 0.4 + 1.0 * u(rng);
      const Point2 start(x - 2.0 * u(rng), 1.0);
      a.hypotheses.emplace_back(Route({start, {x + 20, 1.0}}), SpeedProfile::Constant(v));
      a.hypotheses.emplace_back(Route({start, {x, 1.0}, {x + 0.3, 0.6}, {x + 0.3, -3.0}}),
                                SpeedProfile::Constant(v));
      const double p = 0.5 + 0.4 * u(rng);
      a.probability = {p, 1 - p};
      break;
    }
    case 1: {  // a slower car ahead in the lane, which may stop
      a.footprint = car;
      const double v = 0.3 + 1.2 * u(rng);
      const Path lane = Route({{x, 0.0}, {x + 60, 0.0}});
      a.hypotheses.emplace_back(lane, SpeedProfile::Constant(v));
      const double t_stop = 0.5 + 2 * u(rng);
      a.hypotheses.emplace_back(lane, SpeedProfile::Piecewise({{t_stop, v}, {t_stop + 0.7, 0.0}}));
      a.probability = {0.7, 0.3};
      break;
    }
    case 2: {  // a car crossing the ego's lane at an intersection
      a.footprint = car;
      const double v = 0.8 + 1.7 * u(rng), y0 = -1.0 - 4.0 * u(rng);
      a.hypotheses.emplace_back(Route({{x, y0}, {x, 8.0}}), SpeedProfile::Constant(v));
      a.probability = {1.0};
      break;
    }
    default: {  // an oncoming car that goes straight or turns across the ego's lane
      a.footprint = car;
      const double v = 0.8 + 1.2 * u(rng);
      const Point2 start(x + 3.0 + 3.0 * u(rng), 0.6);
      a.hypotheses.emplace_back(Route({start, {x - 30, 0.6}}), SpeedProfile::Constant(v));
      a.hypotheses.emplace_back(Route({start, {x + 0.4, 0.6}, {x, 0.2}, {x, -5.0}}),
                                SpeedProfile::Constant(v));
      const double p = 0.6 + 0.3 * u(rng);
      a.probability = {p, 1 - p};
      break;
    }
  }
  return a;
}

TEST(SpeedPlannerDenseTimeTest, PlansFromAgentMotionNeverOverlapTheInflatedAgents) {
  const Path ego_path = Route({{-10.0, 0.0}, {60.0, 0.0}});
  const Footprint ego{0.5, 0.3, 0.15};  // 1/10-scale car, reference point on the rear axle
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SpeedPlanner planner;
  int checked = 0;
  double closest = 1e300;
  for (int c = 0; c < 120; ++c) {
    PlanningProblem p;
    p.horizon = {0.1, 50};
    p.ego = {0.0, 0.5 + 2.0 * u(rng), 0.0};
    p.planner = c % 3 == 2 ? PlannerKind::kConservative : PlannerKind::kMulti;
    p.decision.mode = DecisionConfig::Mode::kSearch;
    p.decision.reveal_time = 0.5 + 1.5 * u(rng);
    const double margin = 0.03 + 0.12 * u(rng);
    std::vector<Agent> agents;
    const int k = 1 + static_cast<int>(u(rng) * 2);
    for (int i = 0; i < k; ++i) agents.push_back(RandomAgent(rng, i));
    // obstacles per agent and hypothesis, sampled on the planning clock as the stack does
    std::vector<std::vector<std::vector<StObstacle>>> obs(agents.size());
    for (size_t i = 0; i < agents.size(); ++i) {
      for (const AgentMotion& m : agents[i].hypotheses) {
        obs[i].push_back(ObstaclesFromTrajectory(
            ego_path, ego, SampleTrajectory(m, 0.0, p.horizon.dt, p.horizon.steps),
            agents[i].footprint, margin, agents[i].name));
      }
    }
    // joint futures: every combination of the agents' hypotheses
    std::vector<std::vector<int>> combos{{}};
    for (const Agent& a : agents) {
      std::vector<std::vector<int>> next;
      for (const std::vector<int>& cmb : combos) {
        for (size_t h = 0; h < a.hypotheses.size(); ++h) {
          next.push_back(cmb);
          next.back().push_back(static_cast<int>(h));
        }
      }
      combos = next;
    }
    for (size_t f = 0; f < combos.size(); ++f) {
      Future fut{"f" + std::to_string(f), 1.0, {}};
      for (size_t i = 0; i < agents.size(); ++i) {
        fut.probability *= agents[i].probability[combos[f][i]];
        const std::vector<StObstacle>& o = obs[i][combos[f][i]];
        fut.obstacles.insert(fut.obstacles.end(), o.begin(), o.end());
      }
      p.futures.push_back(std::move(fut));
    }
    planner.Reset();
    const Plan plan = planner.MakePlan(p);
    if (!Checked(plan)) continue;
    ++checked;
    const int dense = static_cast<int>(std::lround(p.horizon.steps * p.horizon.dt / kDenseDt));
    // every agent's inflated box at every millisecond, per hypothesis
    std::vector<std::vector<std::vector<Box>>> boxes(agents.size());
    for (size_t i = 0; i < agents.size(); ++i) {
      for (const AgentMotion& m : agents[i].hypotheses) {
        boxes[i].emplace_back();
        for (int k = 0; k <= dense; ++k) {
          boxes[i].back().push_back(AgentBox(m.PoseAt(k * kDenseDt), agents[i].footprint, margin));
        }
      }
    }
    for (size_t bi = 0; bi < plan.branches.size(); ++bi) {
      const PlanBranch& b = plan.branches[bi];
      if (b.dropped) continue;
      for (int m = 0; m <= dense; ++m) {
        const double t = m * kDenseDt;
        const Box e = EgoBox(ego_path, ego, SAt(b.trajectory, p.horizon.dt, t));
        for (size_t i = 0; i < agents.size(); ++i) {
          const double depth = OverlapDepth(e, boxes[i][combos[bi][i]][m]);
          closest = std::min(closest, -depth);
          ASSERT_LE(depth, kTol) << "case " << c << " branch " << bi << " agent " << i
                                 << " t=" << t;
        }
      }
    }
  }
  EXPECT_GT(checked, 60);
  EXPECT_LT(closest, 0.05);  // the cases do come close: the property is exercised
}

}  // namespace
}  // namespace ddp::planner
