#include "twin/report/report_markdown.h"

#include <ostream>
#include <sstream>

#include "planner/core/planning_problem.h"
#include "twin/io/number_format.h"
#include "twin/report/perturbation.h"

namespace ddp::twin {

namespace {

std::string Rate(const RateEstimate& r) {
  return std::to_string(r.count) + "/" + std::to_string(r.n) + " = " +
         FormatFixed(100 * r.rate, 1) + " % [" + FormatFixed(100 * r.lo, 1) + ", " +
         FormatFixed(100 * r.hi, 1) + " %]";
}

std::string Mean(const MeanEstimate& e, int digits = 2) {
  if (e.n == 0) return "–";
  return FormatFixed(e.mean, digits) + " [" + FormatFixed(e.lo, digits) + ", " +
         FormatFixed(e.hi, digits) + "]";
}

std::string Cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

namespace {

// how the report was made: command, scenarios, seeds, statistics
void WriteMethod(std::ostream& md, const ReportMethod& m) {
  md << "# Claims report\n\n"
     << "```sh\n"
     << m.command << "\n```\n\n"
     << "- Scenarios: ";
  for (size_t i = 0; i < m.scenarios.size(); ++i)
    md << (i ? ", " : "") << "`" << m.scenarios[i] << "`";
  md << ".\n- Every scenario × truth (each combination of the agents' futures) × planner "
        "(multi, most_likely, conservative) × "
     << m.seeds
     << " seeds; seed i is the scenario's seed + i (the observation and localisation noise "
        "follow it), so seed 0 is the run `twin sweep` makes. The three planners of one "
        "scenario, truth and seed form a pair (they saw the same noise).\n"
     << "- " << m.runs << " runs";
  if (!m.shard.empty()) {
    md << " (shard " << m.shard
       << ": only the scenario × truth × seed groups g with g mod N = I; the numbers cover "
          "this shard alone)";
  }
  if (m.missing > 0) {
    md << " (**partial**: merged from shards that lacked " << m.missing << " of the manifest's "
       << m.runs + m.missing << " runs; the numbers cover the runs present)";
  }
  md << "; every run's metrics are in `runs.json`.\n"
     << "- Means carry 95 % confidence intervals from Student's t over the samples (paired "
        "differences where two planners are compared); rates carry 95 % Wilson score "
        "intervals. \"Brakes at its limit\": a peak deceleration ≥ "
     << FormatFixed(100 * m.claim_options.brake_limit_fraction, 0)
     << " % of the scenario's |a_min| (from "
        "`max_brake_decel_mps2`). multi is \"less safe\" on clearance only where it came closer "
        "than "
        "conservative and under "
     << FormatFixed(m.claim_options.clearance_floor_m)
     << " m. An \"unlikely truth\" is any joint future "
        "less probable than the most probable one.\n\n";
}

// the claims table, each verdict with its numbers
void WriteClaims(std::ostream& md, const ClaimsReport& claims) {
  md << "## Claims\n\n| # | claim | from | n | numbers | verdict |\n|---|---|---|---|---|---|\n";
  for (const ClaimRow& r : claims.claims) {
    std::string numbers;
    for (const LabelledRate& x : r.rates)
      numbers += (numbers.empty() ? "" : "; ") + x.label + ": " + Rate(x.rate);
    for (const LabelledMean& x : r.means) {
      numbers += (numbers.empty() ? "" : "; ") + x.label + ": " + Mean(x.mean) + " " + x.unit;
    }
    md << "| " << r.id << " | " << Cell(r.claim) << " | " << (r.paper ? "paper, " : "ours: ")
       << Cell(r.reference) << " | " << r.n << " " << r.unit << " | " << Cell(numbers) << " | **"
       << ToString(r.verdict) << "**: " << Cell(r.why) << " |\n";
  }
}

// time to the goal per scenario and truth, multi against conservative
void WriteTimes(std::ostream& md, const ClaimsReport& claims) {
  md << "\n## Time to the goal, multi against conservative\n\n"
        "Seeds where both reached the goal; gain = conservative − multi (> 0: multi sooner). "
        "The weighted row weighs each truth by its probability, per seed, over the seeds where "
        "every truth of the scenario has a pair.\n\n"
        "| scenario | truth | p | pairs | multi (s) | conservative (s) | gain (s) | gain |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const TimeRow& t : claims.times) {
    md << "| " << t.scenario << " | " << Cell(t.truth)
       << (t.truth != "weighted" && !t.likely ? " (unlikely)" : "") << " | "
       << (t.truth == "weighted" ? std::string("–") : FormatFixed(t.probability, 3)) << " | "
       << t.pairs << " | " << Mean(t.multi_s) << " | " << Mean(t.conservative_s) << " | "
       << Mean(t.gain_s) << " | " << (t.pairs ? FormatFixed(t.gain_percent, 1) + " %" : "–")
       << " |\n";
  }
}

// the three planners' speed at the reveal
void WriteReveals(std::ostream& md, const ClaimsReport& claims) {
  md << "\n## Speed at the reveal\n\n"
        "The ego's true speed (m/s) at the first planning cycle that told the futures apart "
        "(each planner's own run; the reveal follows from the agents' observations, so it "
        "is the same time for all three).\n\n"
        "| scenario | truth | n | reveal (s) | multi | most_likely | conservative |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const RevealRow& r : claims.reveals) {
    md << "| " << r.scenario << " | " << Cell(r.truth) << " | " << r.n << " | " << Mean(r.reveal_s)
       << " | " << Mean(r.multi_mps) << " | " << Mean(r.most_likely_mps) << " | "
       << Mean(r.conservative_mps) << " |\n";
  }
}

// the perturbations beyond the paper, per level and planner
void WriteRobustness(std::ostream& md, const std::vector<RobustnessRow>& robustness) {
  md << "\n## Robustness beyond the paper\n\n"
        "Perturbations the paper does not test, over the same scenarios, truths and seeds: "
        "observation noise scaled (the planner's noise model is told the new level; a "
        "scenario without noise scales 0.02 m / 0.02 rad), a truth that deviates from every "
        "hypothesis (every agent plays its true script later or sooner, or faster or slower "
        "along the same route: `twin/scenario/truth_deviation.h`; the planner still predicts the "
        "script as written), and actuation latency in the emulated VESC.\n\n"
        "| perturbation | planner | runs | collisions | at-fault collisions | emergency stops | "
        "fallbacks | goal reached | min clearance (m) | min TTC (s) | runs with a TTC |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RobustnessRow& r : robustness) {
    md << "| " << DescribePerturbation(r.perturbation) << " | " << planner::ToString(r.planner)
       << " | " << r.collisions.n << " | " << Rate(r.collisions) << " | " << Rate(r.at_fault)
       << " | " << Rate(r.emergencies) << " | " << Rate(r.fallbacks) << " | " << Rate(r.goal)
       << " | " << Mean(r.min_clearance_m) << " | "
       << (r.min_ttc_s ? FormatFixed(*r.min_ttc_s, 2) : std::string("–")) << " | "
       << Rate(r.with_ttc) << " |\n";
  }
  md << "\n(at-fault: a contact while the ego moved that no agent made by running into it from "
        "behind, nuPlan's rule; emergency stops, fallbacks: runs with at least one such plan; "
        "min TTC: the lowest time-to-collision of the runs, the ego and each agent held at "
        "their velocities, within 3 s; runs with a TTC: those whose extrapolation overlapped "
        "within 3 s at some tick.)\n";
}

// the plots of seed 0, when there are any
void WritePlots(std::ostream& md, const std::vector<PlotFiles>& plots) {
  if (!plots.empty()) {
    md << "\n## Plots\n\nSeed 0 of each scenario and truth: the true speed of the three "
          "planners (the reveal dashed), and multi's last plan before the reveal in the ST "
          "plane — each future's obstacles as bands, the trunk up to t_d, a branch per "
          "future. Each plot's data and gnuplot script lie beside it.\n\n";
    for (const PlotFiles& p : plots) {
      md << "### " << p.scenario << ", truth " << p.truth << "\n\n![speed](" << p.speed_png
         << ")\n";
      if (p.st_png) md << "![ST graph before the reveal](" << *p.st_png << ")\n";
      md << "\n";
    }
  }
}

}  // namespace

std::string ReportMarkdown(const ReportMethod& m, const ClaimsReport& claims,
                           const std::vector<RobustnessRow>& robustness,
                           const std::vector<PlotFiles>& plots) {
  std::ostringstream md;
  WriteMethod(md, m);
  WriteClaims(md, claims);
  WriteTimes(md, claims);
  WriteReveals(md, claims);
  WriteRobustness(md, robustness);
  WritePlots(md, plots);
  return md.str();
}

}  // namespace ddp::twin
