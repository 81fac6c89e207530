// report.md (twin/report/report_markdown.h) from hand-made claims, tables, robustness rows
// and plots: each number in its format (rates with Wilson intervals in %, means with their
// interval, no "-0.00"), table cells escaped, and the optional parts only when they apply.

#include "twin/report/report_markdown.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ddp::twin {
namespace {

ReportMethod Method() {
  ReportMethod m;
  m.command = "twin report ped.yaml car.yaml --seeds 2 --out r";
  m.scenarios = {"ped", "car"};
  m.seeds = 2;
  m.runs = 12;
  return m;
}

ClaimsReport Claims() {
  ClaimsReport c;
  c.claims.push_back({"P1",
                      true,
                      "§II",
                      "multi never collides",
                      2,
                      "runs",
                      {{"collisions", RateWithCi(0, 2)}},
                      {},
                      Verdict::kHolds,
                      "0 of 2 runs collided"});
  c.claims.push_back({"O9",
                      false,
                      "a|b",
                      "left|right",
                      3,
                      "pairs",
                      {{"x", RateWithCi(2, 3)}},
                      {{"gain", MeanWithCi({0.3, 0.5, 0.7}), "s"}},
                      Verdict::kFails,
                      "why|not"});
  c.claims.push_back({"O8",
                      false,
                      "ours",
                      "nothing yet",
                      0,
                      "runs",
                      {},
                      {{"m", {}, "m"}},
                      Verdict::kNoData,
                      "none"});
  TimeRow t{"ped",
            "ped=crosses",
            0.2,
            false,
            2,
            MeanWithCi({9.0, 10.0}),
            MeanWithCi({10.0, 11.0}),
            MeanWithCi({0.5, 1.0}),
            100.0 * 0.75 / 10.5};
  c.times.push_back(t);
  t.truth = "ped=walks_on";
  t.probability = 0.8;
  t.likely = true;
  c.times.push_back(t);
  c.times.push_back({"ped", "weighted", 1.0, false, 0, {}, {}, {}, 0.0});
  c.reveals.push_back({"ped", "ped=crosses", 1, MeanWithCi({4.3}), MeanWithCi({-0.001}),
                       MeanWithCi({2.5}), MeanWithCi({1.0})});
  return c;
}

std::vector<RobustnessRow> Robustness() {
  return {{{PerturbationKind::kShift, -0.5},
           planner::PlannerKind::kMostLikely,
           RateWithCi(1, 2),
           RateWithCi(1, 2),
           RateWithCi(0, 2),
           RateWithCi(2, 2),
           RateWithCi(1, 2),
           MeanWithCi({0.25, 0.45}),
           0.8,
           RateWithCi(1, 2)}};
}

bool Has(const std::string& md, const std::string& line) {
  return md.find(line) != std::string::npos;
}

TEST(ReportMarkdown, MethodSaysHowTheReportWasMade) {
  const std::string md = ReportMarkdown(Method(), Claims(), Robustness(), {});
  EXPECT_EQ(md.rfind("# Claims report\n\n```sh\ntwin report ped.yaml car.yaml --seeds 2 --out r\n"
                     "```\n\n- Scenarios: `ped`, `car`.\n",
                     0),
            0U);
  EXPECT_TRUE(Has(md, "× 2 seeds; seed i is the scenario's seed + i"));
  EXPECT_TRUE(Has(md, "\n- 12 runs; every run's metrics are in `runs.json`.\n"));
  EXPECT_TRUE(Has(md,
                  "a peak deceleration ≥ 80 % of the scenario's |a_min| (from "
                  "`max_brake_decel_mps2`)"));
  EXPECT_TRUE(Has(md, "came closer than conservative and under 0.05 m."));
  EXPECT_FALSE(Has(md, "shard"));
  ReportMethod sharded = Method();
  sharded.shard = "1/2";
  EXPECT_TRUE(Has(ReportMarkdown(sharded, Claims(), Robustness(), {}),
                  "\n- 12 runs (shard 1/2: only the scenario × truth × seed groups g with g mod N "
                  "= I; the numbers cover this shard alone); every run's metrics"));
}

TEST(ReportMarkdown, ClaimRowsWithTheirNumbersAndVerdicts) {
  const std::string md = ReportMarkdown(Method(), Claims(), Robustness(), {});
  EXPECT_TRUE(Has(md,
                  "| P1 | multi never collides | paper, §II | 2 runs | collisions: 0/2 = "
                  "0.0 % [0.0, 65.8 %] | **holds**: 0 of 2 runs collided |\n"));
  // '|' inside a cell is escaped; rates, then means
  EXPECT_TRUE(Has(md,
                  "| O9 | left\\|right | ours: a\\|b | 3 pairs | x: 2/3 = 66.7 % [20.8, "
                  "93.9 %]; gain: 0.50 [0.00, 1.00] s | **fails**: why\\|not |\n"));
  EXPECT_TRUE(Has(md, "| O8 | nothing yet | ours: ours | 0 runs | m: – m | **no data**: none |\n"));
}

TEST(ReportMarkdown, TimeAndRevealTables) {
  const std::string md = ReportMarkdown(Method(), Claims(), Robustness(), {});
  EXPECT_TRUE(Has(md,
                  "| ped | ped=crosses (unlikely) | 0.200 | 2 | 9.50 [3.15, 15.85] | 10.50 "
                  "[4.15, 16.85] | 0.75 [-2.43, 3.93] | 7.1 % |\n"));
  EXPECT_TRUE(Has(md, "| ped | ped=walks_on | 0.800 | 2 | "));
  EXPECT_TRUE(Has(md, "| ped | weighted | – | 0 | – | – | – | – |\n"));
  // -0.001 m/s prints as 0.00, with no sign
  EXPECT_TRUE(Has(md,
                  "| ped | ped=crosses | 1 | 4.30 [4.30, 4.30] | 0.00 [0.00, 0.00] | 2.50 "
                  "[2.50, 2.50] | 1.00 [1.00, 1.00] |\n"));
}

TEST(ReportMarkdown, RobustnessRowsDescribeTheirPerturbation) {
  const std::string md = ReportMarkdown(Method(), Claims(), Robustness(), {});
  EXPECT_TRUE(Has(md,
                  "| truth 0.5 s sooner | most_likely | 2 | 1/2 = 50.0 % [9.5, 90.5 %] | "
                  "1/2 = 50.0 % [9.5, 90.5 %] | 0/2 = 0.0 % [0.0, 65.8 %] | 2/2 = 100.0 % [34.2, "
                  "100.0 %] | 1/2 = 50.0 % "
                  "[9.5, 90.5 %] | 0.35 [-0.92, 1.62] | 0.80 | 1/2 = 50.0 % [9.5, 90.5 %] |\n"));
  EXPECT_TRUE(Has(md, "| collisions | at-fault collisions | emergency stops |"));
  EXPECT_TRUE(Has(md, "| min clearance (m) | min TTC (s) | runs with a TTC |"));
}

TEST(ReportMarkdown, PlotsOnlyWhenDrawn) {
  EXPECT_FALSE(Has(ReportMarkdown(Method(), Claims(), Robustness(), {}), "## Plots"));
  const std::vector<PlotFiles> plots = {
      {"ped", "ped=crosses", "plots/a__speed.png", "plots/a__st.png"},
      {"ped", "ped=walks_on", "plots/b__speed.png", std::nullopt}};
  const std::string md = ReportMarkdown(Method(), Claims(), Robustness(), plots);
  EXPECT_TRUE(Has(md, "\n## Plots\n\n"));
  EXPECT_TRUE(Has(md,
                  "### ped, truth ped=crosses\n\n![speed](plots/a__speed.png)\n![ST graph "
                  "before the reveal](plots/a__st.png)\n\n"));
  EXPECT_TRUE(Has(md, "### ped, truth ped=walks_on\n\n![speed](plots/b__speed.png)\n\n"));
  EXPECT_EQ(md.substr(md.size() - 2), "\n\n");
}

}  // namespace
}  // namespace ddp::twin
