#pragma once

/// @file
/// What `twin report` and `twin report merge` write, the one writer of both: --out checked and
/// made, report.md, runs.json and plots/ registered with the all-or-nothing outputs
/// (twin/io/output_files) and streamed from the runs' results, and the verdicts printed. A
/// merge of shards therefore writes the bytes a single-machine run writes.

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "twin/io/output_files.h"
#include "twin/report/claims.h"
#include "twin/report/report_case.h"
#include "twin/report/report_markdown.h"

namespace ddp::twin {

/// --out names a directory or nothing yet, in an existing folder; else ReportUsageError.
void CheckReportOut(const std::string& out);

/// --out, made if missing; removed again (if still empty) unless Keep() was called — a failure
/// or a stop signal unwinding the command — so a report that wrote nothing leaves nothing.
class ReportOutFolder final {
 public:
  explicit ReportOutFolder(const std::string& out);
  ~ReportOutFolder();
  ReportOutFolder(const ReportOutFolder&) = delete;
  ReportOutFolder& operator=(const ReportOutFolder&) = delete;
  void Keep() { kept_ = true; }

 private:
  std::filesystem::path dir_;
  bool made_ = false;
  bool kept_ = false;
};

/// Registers dir/runs.json, dir/report.md and, with plots, dir/plots/ with `outputs`.
void AddReportOutputs(OutputFiles& outputs, const std::filesystem::path& dir, bool plots);

/// What StreamReport wrote.
struct WrittenReport {
  ClaimsReport claims;
  std::size_t runs = 0;
  std::size_t pictures = 0;  ///< PNGs drawn
};

/// Computes the claims and the robustness table of the results' runs, draws the plots with
/// gnuplot's `terminal` (none when empty) and streams runs.json and report.md into the
/// outputs' temporaries (AddReportOutputs; not committed). method.runs is set here.
WrittenReport StreamReport(OutputFiles& outputs, ReportMethod method,
                           const std::vector<CaseResult>& results, const std::string& terminal);

/// One line per claim on `out`: id, verdict, claim and why.
void PrintVerdicts(const ClaimsReport& claims, std::ostream& out);

}  // namespace ddp::twin
