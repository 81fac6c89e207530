#pragma once

/// @file
/// `twin report SCENARIOS... --seeds N --out DIR`: runs every scenario × truth × planner ×
/// seed (and each robustness perturbation), in parallel child processes, and writes
/// DIR/report.md, DIR/runs.json and DIR/plots/ (README, "The claims report"). Nothing is made
/// before every input is checked: the options, gnuplot, every scenario parsed, their names
/// distinct and usable as plot file names, no output on an input; only then is DIR created.
/// report.md, runs.json and plots/ are written all or nothing (twin/io/output_files: their
/// temporaries are made before the first run, plots/ drawn in a staging folder; a failed run
/// or a stop signal leaves all three as they were, and removes DIR again if it made it).
/// twin_main.cc only parses the command line into a ReportRequest.

#include <ostream>
#include <string>
#include <vector>

#include "twin/io/input_error.h"

namespace ddp::twin {

/// A bad option of `twin report`; what() is one line naming it (the CLI exits 2).
struct ReportUsageError : InputError {
  using InputError::InputError;
};

/// The options as typed (validated by RunReport, so every message names its option).
struct ReportRequest {
  std::vector<std::string> scenarios;
  std::string seeds;
  std::string out;
  std::string shard;  ///< "I/N" or empty
  std::string solver;
  std::string jobs;  ///< empty: one per core
  /// Robustness levels, comma-separated, or "none".
  std::string noise = "3";
  std::string shift = "-0.5,0.5";
  std::string speed = "0.7,1.3";
  std::string latency = "0.1";
  std::string margin;  ///< one safety margin (m) for every agent; empty: the scenarios' own
  bool no_plots = false;
  /// Print the manifest (the runs, with their ids) instead of running them.
  bool manifest = false;
  std::string command_line;  ///< written into the report
  /// The command line word by word (command_line is them joined by spaces), recorded in a
  /// shard's shard.json so that the merge can quote the unsharded command; empty: command_line.
  std::vector<std::string> argv;
};

/// Validates the request (ReportUsageError), finds gnuplot unless no_plots (a missing one is
/// a ReportUsageError, found before any run), loads the scenarios (InputError), runs and
/// writes the report. A job failing in a child process throws ChildJobError with the status
/// it would have had here (twin/report/command_exit.h); a stop signal, StopRequested. Progress goes
/// to `log`, the verdicts and the files written to `out`. Returns 0 once the report is written: a
/// claim that fails is a finding, not an error.
int RunReport(const ReportRequest& request, std::ostream& out, std::ostream& log);

}  // namespace ddp::twin
