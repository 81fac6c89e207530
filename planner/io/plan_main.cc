// plan PROBLEM.json — prints the plan (FORMATS.md §2) for a planning problem (§1).
// Exit status: 0 plan printed; 2 bad input or usage (one line on stderr naming the field);
// 1 another failure (the plan could not be written, memory ran out); 70 an internal error, a
// bug in ddplan (planner/io/exit_status.h). Nothing is printed on stdout unless the whole plan
// is ready.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/core/escape_control.h"
#include "planner/core/input_limits.h"
#include "planner/decide/speed_planner.h"
#include "planner/io/cli_numbers.h"
#include "planner/io/exit_status.h"
#include "planner/io/input_file.h"
#include "planner/io/plan_json.h"
#include "planner/io/problem_json.h"
#include "planner/qp/qp_registry.h"

namespace {

using ddp::planner::EscapeControl;
using ddp::planner::kExitBadInput;
using ddp::planner::ShownName;
// The integer options: four times their defaults (64, 16), so that the worst case the README
// measures with both at their maximum is the worst case (4096 ran past 280 s and 1.3 GB on
// `conflict 16 1000`; the QP work grows linearly with --max-problems, the pairing search with
// --basin-cap).
constexpr int kMaxBasinCapOption = 256;
constexpr int kMaxProblemsOption = 64;

// At most kMaxProblemBytes + 1 bytes, so that a larger input (or /dev/zero) is refused after
// reading that much, with bounded memory. Empty optional: the file cannot be read.
std::optional<std::string> ReadBounded(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text;
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  const std::size_t cap = ddp::planner::kMaxProblemBytes + 1;
  while (in && text.size() < cap) {
    const std::size_t old = text.size();
    text.resize(std::min(cap, old + kChunk));
    in.read(text.data() + old, static_cast<std::streamsize>(text.size() - old));
    text.resize(old + static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return std::nullopt;
  return text;
}

std::string JoinNames() {
  std::string s;
  for (const std::string& n : ddp::planner::QpSolverNames()) s += (s.empty() ? "" : "|") + n;
  return s;
}

// One line on stderr and the exit status for the exception being handled (only inside a catch).
int ReportFailure() {
  const ddp::planner::ExitReport report = ddp::planner::ReportCurrentException();
  std::cerr << "plan: " << EscapeControl(report.message) << "\n";
  return report.status;
}

int Main(int argc, char** argv) {
  using namespace ddp::planner;
  CLI::App app{
      "Delayed-decision multi-future speed planner: reads a planning problem (JSON), "
      "prints the plan (JSON) on stdout."};
  std::string path;
  PlannerOptions options;
  std::string pairing = "closest";
  bool compact = false;
  app.add_option("PROBLEM", path, "planning problem JSON file (models/FORMATS.md §1)")->required();
  app.add_option("--solver", options.solver, "QP backend: " + JoinNames() + " (default: first)");
  app.add_option("--pairing", pairing, "basin pairing across futures: closest|exhaustive")
      ->check(CLI::IsMember({"closest", "exhaustive"}));
  app.add_option("--probability-floor", options.probability_floor,
                 "drop futures less probable than this")
      ->check(FiniteRange(0.0, 1.0));
  app.add_option("--basin-cap", options.basins.cap, "at most this many basins per future")
      ->check(WholeRange(1, kMaxBasinCapOption));
  app.add_option("--max-problems", options.max_problems,
                 "pairings handed to the QP, best approximate cost first")
      ->check(WholeRange(1, kMaxProblemsOption));
  app.add_flag("--compact", compact, "print the plan on one line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // one line naming the option (CLI11's own exit() adds a second: "Run with --help ...")
    std::cerr << "plan: " << EscapeControl(e.what()) << "\n";
    return kExitBadInput;
  }
  options.pairing = pairing == "exhaustive" ? PlannerOptions::Pairing::kExhaustive
                                            : PlannerOptions::Pairing::kClosest;

  ddp::planner::RequireRegularFile(path);  // a FIFO would block the open: exit 2, no hang
  const std::optional<std::string> text = ReadBounded(path);
  if (!text) {
    std::cerr << "plan: " << ShownName(path) << ": cannot open file\n";
    return kExitBadInput;
  }
  PlanningProblem problem;
  try {
    problem = ParseProblem(*text);
  } catch (const ProblemError& e) {
    std::cerr << "plan: " << ShownName(path) << ": " << EscapeControl(e.what()) << "\n";
    return kExitBadInput;
  }
  try {
    SpeedPlanner planner(options);
    const Plan plan = planner.MakePlan(problem);
    if (!std::isfinite(plan.cost)) throw std::logic_error("the plan's cost is not finite");
    const std::string out = PlanToJson(plan).dump(compact ? -1 : 2);
    std::cout << out << "\n";
    std::cout.flush();
    return std::cout ? 0 : kExitFailure;
  } catch (...) {
    return ReportFailure();  // bad input (an unknown --solver) exits 2, a bug in ddplan 70
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Main catches what the planner throws; this is the last net (e.g. std::bad_alloc while
  // printing the usage text), so that no exception leaves main
  try {
    return Main(argc, argv);
  } catch (...) {
    return ReportFailure();
  }
}
