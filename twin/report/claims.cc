#include "twin/report/claims.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <tuple>
#include <utility>

#include "twin/io/number_format.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/truth_text.h"

namespace ddp::twin {

namespace {

std::string Of(size_t count, size_t n, const std::string& what) {
  return std::to_string(count) + " of " + std::to_string(n) + " " + what;
}

std::string Ci(const MeanEstimate& e, const std::string& unit) {
  return FormatFixed(e.mean) + " " + unit + " [" + FormatFixed(e.lo) + ", " + FormatFixed(e.hi) +
         "]";
}

// The three planners' runs of one scenario, truth and seed index.
struct Group {
  const ReportRun* multi = nullptr;
  const ReportRun* most_likely = nullptr;
  const ReportRun* conservative = nullptr;
};

struct TruthKey {
  std::string scenario;
  std::string truth;
  bool operator<(const TruthKey& o) const {
    return std::tie(scenario, truth) < std::tie(o.scenario, o.truth);
  }
};

// Runs grouped per (scenario, truth) in the order they first appear, then per seed index.
struct Grouped {
  std::vector<TruthKey> truths;  // first-appearance order
  std::map<TruthKey, std::map<int, Group>> groups;
  std::map<TruthKey, std::pair<double, bool>> probability;  // truth probability, likely
  std::vector<std::string> scenarios;                       // first-appearance order
};

Grouped GroupRuns(const std::vector<ReportRun>& runs) {
  Grouped g;
  for (const ReportRun& r : runs) {
    if (r.perturbation.kind != PerturbationKind::kNone) continue;
    const TruthKey key{r.metrics.scenario, TruthText(r.metrics.truth)};
    if (!g.groups.count(key)) {
      g.truths.push_back(key);
      g.probability[key] = {r.truth_probability, r.likely_truth};
      if (std::find(g.scenarios.begin(), g.scenarios.end(), r.metrics.scenario) ==
          g.scenarios.end()) {
        g.scenarios.push_back(r.metrics.scenario);
      }
    }
    Group& group = g.groups[key][r.seed_index];
    if (r.By(planner::PlannerKind::kMulti)) group.multi = &r;
    if (r.By(planner::PlannerKind::kMostLikely)) group.most_likely = &r;
    if (r.By(planner::PlannerKind::kConservative)) group.conservative = &r;
  }
  return g;
}

template <typename F>
void ForEachGroup(const Grouped& g, F&& f) {
  for (const TruthKey& key : g.truths) {
    for (const auto& [seed, group] : g.groups.at(key)) f(key, seed, group);
  }
}

bool AtLimit(const ReportRun& r, const ClaimOptions& o) {
  return r.metrics.max_brake_decel_mps2 >= o.brake_limit_fraction * std::abs(r.a_min);
}

void Decide(ClaimRow& row, bool holds) {
  row.verdict = row.n == 0 ? Verdict::kNoData : (holds ? Verdict::kHolds : Verdict::kFails);
}

// A verdict on a mean's interval needs an interval: two samples at least.
void DecideOnMeans(ClaimRow& row, std::initializer_list<MeanEstimate> means, bool holds) {
  for (const MeanEstimate& e : means) {
    if (e.n < 2) {
      row.verdict = Verdict::kNoData;
      row.why += " (fewer than 2 samples: no interval)";
      return;
    }
  }
  Decide(row, holds);
}

// P1, O1: a planner never collides.
ClaimRow NeverCollides(const std::vector<ReportRun>& runs, planner::PlannerKind planner,
                       const std::string& id, bool paper) {
  ClaimRow row{id,
               paper,
               "",
               std::string(planner::ToString(planner)) + " never collides",
               0,
               "runs",
               {},
               {},
               Verdict::kNoData,
               ""};
  size_t collided = 0;
  for (const ReportRun& r : runs) {
    if (r.perturbation.kind != PerturbationKind::kNone || !r.By(planner)) continue;
    ++row.n;
    collided += r.metrics.collided;
  }
  row.rates.push_back({"collisions", RateWithCi(collided, row.n)});
  row.why = Of(collided, row.n, "runs collided");
  Decide(row, collided == 0);
  return row;
}

// P2: per pair, multi collides only where conservative does, and never comes closer than
// conservative and the floor.
ClaimRow NeverLessSafe(const Grouped& g, const ClaimOptions& o) {
  ClaimRow row{"P2", true, "", "multi is never less safe than conservative (collisions, min clearance)",
               0, "pairs", {}, {}, Verdict::kNoData, ""};
  size_t worse_collision = 0, worse_clearance = 0;
  std::vector<double> diff;
  ForEachGroup(g, [&](const TruthKey&, int, const Group& gr) {
    if (!gr.multi || !gr.conservative) return;
    ++row.n;
    worse_collision += gr.multi->metrics.collided && !gr.conservative->metrics.collided;
    const double m = gr.multi->metrics.min_clearance_m,
                 c = gr.conservative->metrics.min_clearance_m;
    worse_clearance += m < c && m < o.clearance_floor_m;
    if (std::isfinite(m) && std::isfinite(c)) diff.push_back(m - c);
  });
  row.rates.push_back({"multi collides, conservative not", RateWithCi(worse_collision, row.n)});
  row.rates.push_back(
      {"multi closer than conservative and < " + FormatFixed(o.clearance_floor_m) + " m",
       RateWithCi(worse_clearance, row.n)});
  row.means.push_back({"min clearance multi − conservative", MeanWithCi(diff), "m"});
  row.why = Of(worse_collision, row.n, "pairs where only multi collided") + ", " +
            Of(worse_clearance, row.n, "pairs where multi came closer and under the floor");
  Decide(row, worse_collision == 0 && worse_clearance == 0);
  return row;
}

// P3: wherever conservative reaches the goal, multi does too.
ClaimRow ReachesWhereConservativeDoes(const Grouped& g) {
  ClaimRow row{"P3", true, "", "multi reaches the goal wherever conservative does", 0,
               "pairs where conservative reached", {}, {}, Verdict::kNoData, ""};
  size_t missed = 0;
  ForEachGroup(g, [&](const TruthKey&, int, const Group& gr) {
    if (!gr.multi || !gr.conservative || !gr.conservative->metrics.reached_goal) return;
    ++row.n;
    missed += !gr.multi->metrics.reached_goal;
  });
  row.rates.push_back({"multi misses the goal", RateWithCi(missed, row.n)});
  row.why = Of(missed, row.n, "pairs where multi missed the goal");
  Decide(row, missed == 0);
  return row;
}

// The time table: per scenario × truth, and the weighted row per scenario.
std::vector<TimeRow> TimeRows(const Grouped& g, std::vector<double>* likely_gains,
                              std::vector<double>* unlikely_gains,
                              std::vector<double>* weighted_gains) {
  std::vector<TimeRow> rows;
  for (const std::string& scenario : g.scenarios) {
    // per seed: Σ p·Δ, Σ p·t_multi, Σ p·t_conservative, Σ p over the truths with a pair
    std::map<int, std::array<double, 4>> weighted;
    std::map<int, size_t> truths_with_pair;
    size_t truths = 0;
    for (const TruthKey& key : g.truths) {
      if (key.scenario != scenario) continue;
      ++truths;
      const auto [p, likely] = g.probability.at(key);
      TimeRow row{scenario, key.truth, p, likely, 0, {}, {}, {}, 0.0};
      std::vector<double> tm, tc, gain;
      for (const auto& [seed, gr] : g.groups.at(key)) {
        if (!gr.multi || !gr.conservative || !gr.multi->metrics.time_to_goal_s ||
            !gr.conservative->metrics.time_to_goal_s) {
          continue;
        }
        const double m = *gr.multi->metrics.time_to_goal_s,
                     c = *gr.conservative->metrics.time_to_goal_s;
        tm.push_back(m);
        tc.push_back(c);
        gain.push_back(c - m);
        (likely ? likely_gains : unlikely_gains)->push_back(c - m);
        auto& w = weighted[seed];
        w[0] += p * (c - m);
        w[1] += p * m;
        w[2] += p * c;
        w[3] += p;
        ++truths_with_pair[seed];
      }
      row.pairs = gain.size();
      row.multi_s = MeanWithCi(tm);
      row.conservative_s = MeanWithCi(tc);
      row.gain_s = MeanWithCi(gain);
      row.gain_percent = row.pairs ? 100.0 * row.gain_s.mean / row.conservative_s.mean : 0.0;
      rows.push_back(row);
    }
    // weighted: only seeds where every truth of the scenario has a pair
    TimeRow w{scenario, "weighted", 1.0, false, 0, {}, {}, {}, 0.0};
    std::vector<double> tm, tc, gain;
    for (const auto& [seed, acc] : weighted) {
      if (truths_with_pair[seed] != truths || acc[3] <= 0.0) continue;
      gain.push_back(acc[0] / acc[3]);
      tm.push_back(acc[1] / acc[3]);
      tc.push_back(acc[2] / acc[3]);
      weighted_gains->push_back(acc[0] / acc[3]);
    }
    w.pairs = gain.size();
    w.multi_s = MeanWithCi(tm);
    w.conservative_s = MeanWithCi(tc);
    w.gain_s = MeanWithCi(gain);
    w.gain_percent = w.pairs ? 100.0 * w.gain_s.mean / w.conservative_s.mean : 0.0;
    rows.push_back(w);
  }
  return rows;
}

ClaimRow Sooner(const std::string& id, const std::string& claim, const std::string& unit,
                const std::vector<double>& gains) {
  ClaimRow row{id, true, "", claim, gains.size(), unit, {}, {}, Verdict::kNoData, ""};
  const MeanEstimate e = MeanWithCi(gains);
  size_t sooner = 0;
  for (double d : gains) sooner += d > 0.0;
  row.rates.push_back({"multi sooner", RateWithCi(sooner, gains.size())});
  row.means.push_back({"time to goal conservative − multi", e, "s"});
  row.why = "mean gain " + Ci(e, "s") + (e.lo > 0.0 ? ": the interval lies above 0"
                                                    : ": the interval does not lie above 0");
  DecideOnMeans(row, {e}, e.lo > 0.0);
  return row;
}

// P6: under an unlikely truth that needs a stop, most_likely collides or brakes at its limit.
// Which unlikely truths need a stop is read from the paired multi run (same scenario, truth
// and seed): it came to rest (min speed ≤ kStoppedSpeedMps). An unlikely future that
// threatens no one (five_agents: the oncoming car overtakes) asks nothing of most_likely.
ClaimRow MostLikelyPaysUnderTheUnlikelyTruth(const Grouped& g, const ClaimOptions& o) {
  ClaimRow row{"P6",
               true,
               "",
               "most_likely collides or brakes at its limit (≥ " +
                   FormatFixed(100 * o.brake_limit_fraction, 0) +
                   " % of |a_min|) under an unlikely truth that needs a stop (multi stopped)",
               0,
               "runs",
               {},
               {},
               Verdict::kNoData,
               ""};
  size_t collided = 0, braked = 0;
  std::vector<double> decel;
  for (const TruthKey& key : g.truths) {
    if (g.probability.at(key).second) continue;  // a likely truth
    for (const auto& [seed, gr] : g.groups.at(key)) {
      if (!gr.multi || !gr.most_likely || gr.multi->metrics.min_speed_mps > kStoppedSpeedMps)
        continue;
      const ReportRun& r = *gr.most_likely;
      ++row.n;
      collided += r.metrics.collided;
      braked += !r.metrics.collided && AtLimit(r, o);
      decel.push_back(r.metrics.max_brake_decel_mps2);
    }
  }
  row.rates.push_back({"collided", RateWithCi(collided, row.n)});
  row.rates.push_back({"braked at its limit", RateWithCi(braked, row.n)});
  row.means.push_back({"peak deceleration", MeanWithCi(decel), "m/s²"});
  row.why = Of(collided + braked, row.n, "runs collided or braked at the limit");
  Decide(row, collided + braked == row.n);
  return row;
}

// P7: at the reveal, multi is faster than conservative and slower than most_likely.
ClaimRow DelayedBraking(const Grouped& g, std::vector<RevealRow>* reveals) {
  ClaimRow row{"P7", true, "",
               "delayed braking: at the reveal multi is slower than most_likely and faster than "
               "conservative",
               0, "triples", {}, {}, Verdict::kNoData, ""};
  std::vector<double> over_cons, under_ml;
  size_t faster = 0, slower = 0;
  for (const TruthKey& key : g.truths) {
    RevealRow rr{key.scenario, key.truth, 0, {}, {}, {}, {}};
    std::vector<double> t, vm, vl, vc;
    for (const auto& [seed, gr] : g.groups.at(key)) {
      if (!gr.multi || !gr.most_likely || !gr.conservative ||
          !gr.multi->speed_at_reveal_mps || !gr.most_likely->speed_at_reveal_mps ||
          !gr.conservative->speed_at_reveal_mps) {
        continue;
      }
      const double m = *gr.multi->speed_at_reveal_mps;
      const double l = *gr.most_likely->speed_at_reveal_mps;
      const double c = *gr.conservative->speed_at_reveal_mps;
      t.push_back(*gr.multi->reveal_s);
      vm.push_back(m);
      vl.push_back(l);
      vc.push_back(c);
      over_cons.push_back(m - c);
      under_ml.push_back(l - m);
      faster += m > c;
      slower += m < l;
    }
    rr.n = t.size();
    rr.reveal_s = MeanWithCi(t);
    rr.multi_mps = MeanWithCi(vm);
    rr.most_likely_mps = MeanWithCi(vl);
    rr.conservative_mps = MeanWithCi(vc);
    if (rr.n) reveals->push_back(rr);
  }
  row.n = over_cons.size();
  const MeanEstimate a = MeanWithCi(over_cons), b = MeanWithCi(under_ml);
  row.rates.push_back({"multi faster than conservative", RateWithCi(faster, row.n)});
  row.rates.push_back({"multi slower than most_likely", RateWithCi(slower, row.n)});
  row.means.push_back({"v multi − v conservative", a, "m/s"});
  row.means.push_back({"v most_likely − v multi", b, "m/s"});
  row.why = "multi − conservative " + Ci(a, "m/s") + ", most_likely − multi " + Ci(b, "m/s") +
            (a.lo > 0.0 && b.lo > 0.0 ? ": both intervals lie above 0"
                                      : ": not both intervals lie above 0");
  DecideOnMeans(row, {a, b}, a.lo > 0.0 && b.lo > 0.0);
  return row;
}

// O2: multi never needs an emergency stop.
ClaimRow NoEmergencies(const std::vector<ReportRun>& runs) {
  ClaimRow row{"O2", false, "", "multi never needs an emergency stop", 0, "runs", {}, {},
               Verdict::kNoData, ""};
  size_t with = 0;
  for (const ReportRun& r : runs) {
    if (r.perturbation.kind != PerturbationKind::kNone || !r.By(planner::PlannerKind::kMulti))
      continue;
    ++row.n;
    with += r.metrics.emergencies > 0;
  }
  row.rates.push_back({"runs with an emergency stop", RateWithCi(with, row.n)});
  row.why = Of(with, row.n, "runs had an emergency stop");
  Decide(row, with == 0);
  return row;
}

// O3: having slowed in time, multi handles the unlikely truth without braking at its limit.
ClaimRow PreparedForTheUnlikelyTruth(const std::vector<ReportRun>& runs, const ClaimOptions& o) {
  ClaimRow row{"O3", false, "",
               "under an unlikely truth multi neither collides nor brakes at its limit (it "
               "slowed in time)",
               0, "runs", {}, {}, Verdict::kNoData, ""};
  size_t bad = 0;
  std::vector<double> decel;
  for (const ReportRun& r : runs) {
    if (r.perturbation.kind != PerturbationKind::kNone || !r.By(planner::PlannerKind::kMulti) ||
        r.likely_truth)
      continue;
    ++row.n;
    bad += r.metrics.collided || AtLimit(r, o);
    decel.push_back(r.metrics.max_brake_decel_mps2);
  }
  row.rates.push_back({"collided or braked at its limit", RateWithCi(bad, row.n)});
  row.means.push_back({"peak deceleration", MeanWithCi(decel), "m/s²"});
  row.why = Of(bad, row.n, "runs collided or braked at the limit");
  Decide(row, bad == 0);
  return row;
}

}  // namespace

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kFails:
      return "fails";
    case Verdict::kNoData:
      break;
  }
  return "no data";
}

ClaimsReport ComputeClaims(const std::vector<ReportRun>& runs, const ClaimOptions& options) {
  ClaimsReport report;
  const Grouped g = GroupRuns(runs);
  std::vector<double> likely, unlikely, weighted;
  report.times = TimeRows(g, &likely, &unlikely, &weighted);
  report.claims.push_back(NeverCollides(runs, planner::PlannerKind::kMulti, "P1", true));
  report.claims.push_back(NeverLessSafe(g, options));
  report.claims.push_back(ReachesWhereConservativeDoes(g));
  report.claims.push_back(Sooner("P4", "multi reaches the goal sooner than conservative under the "
                                       "likely truth",
                                 "pairs (likely truth)", likely));
  report.claims.push_back(Sooner("P5",
                                 "multi reaches the goal sooner than conservative, weighted by "
                                 "the futures' probabilities",
                                 "scenario × seed", weighted));
  report.claims.push_back(MostLikelyPaysUnderTheUnlikelyTruth(g, options));
  report.claims.push_back(DelayedBraking(g, &report.reveals));
  report.claims.push_back(NeverCollides(runs, planner::PlannerKind::kConservative, "O1", false));
  report.claims.push_back(NoEmergencies(runs));
  report.claims.push_back(PreparedForTheUnlikelyTruth(runs, options));
  // the unlikely truths' gains are reported (not claimed: multi may stop where
  // conservative, which slowed for it from the start, does not need to)
  ClaimRow u = Sooner("O4", "under an unlikely truth multi is not slower than conservative",
                      "pairs (unlikely truths)", unlikely);
  u.paper = false;
  const MeanEstimate e = MeanWithCi(unlikely);
  u.why = "mean gain " + Ci(e, "s") +
          (e.hi >= 0.0 ? ": the interval reaches 0 or above" : ": the interval lies below 0");
  DecideOnMeans(u, {e}, e.hi >= 0.0);
  report.claims.push_back(u);
  static const std::map<std::string, std::string> kReferences = {
      {"P1", "§II catastrophic assertion; §III-D"},
      {"P2", "§I (constraints, not penalties)"},
      {"P3", "§I (a cautious policy unnecessarily brakes)"},
      {"P4", "§I Fig. 1 (not the overly conservative assumption)"},
      {"P5", "§I (expected reward; only one future is true)"},
      {"P6", "§I (wrong 20 % of the time); §V (not able to respond)"},
      {"P7", "§I Fig. 1; §V (we do not immediately brake)"},
      {"O1", "the baseline's purpose"},
      {"O2", "the fallback is the exception"},
      {"O3", "what slowing beforehand buys"},
      {"O4", "the price of the unlikely future"}};
  for (ClaimRow& row : report.claims) row.reference = kReferences.at(row.id);
  return report;
}

}  // namespace ddp::twin
