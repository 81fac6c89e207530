#include "twin/report/report_writer.h"

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <system_error>

#include "twin/report/report_command.h"
#include "twin/report/report_plots.h"
#include "twin/report/robustness.h"

namespace ddp::twin {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void BadOut(const std::string& out, const std::string& why) {
  throw ReportUsageError("--out: '" + out + "': " + why);
}

}  // namespace

// checked only here; made by ReportOutFolder once every input is checked
void CheckReportOut(const std::string& out) {
  if (out.empty()) throw ReportUsageError("--out: required; the directory for the report");
  const fs::path dir(out);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) BadOut(out, "exists and is not a directory");
    if (::access(dir.c_str(), W_OK | X_OK) != 0) BadOut(out, "cannot write there");
  } else if (!fs::is_directory(fs::absolute(dir).parent_path(), ec)) {
    BadOut(out, "its parent directory does not exist");
  }
}

ReportOutFolder::ReportOutFolder(const std::string& out) : dir_(out) {
  std::error_code ec;
  if (fs::is_directory(dir_, ec)) return;
  if (!fs::create_directory(dir_, ec) || ec) BadOut(out, "cannot create it");
  made_ = true;
}

ReportOutFolder::~ReportOutFolder() {
  std::error_code ec;
  if (made_ && !kept_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

void AddReportOutputs(OutputFiles& outputs, const fs::path& dir, bool plots) {
  outputs.Add("--out (runs.json)", dir / "runs.json");
  outputs.Add("--out (report.md)", dir / "report.md");
  if (plots) outputs.AddDirectory("--out (plots/)", dir / "plots");
}

WrittenReport StreamReport(OutputFiles& outputs, ReportMethod method,
                           const std::vector<CaseResult>& results, const std::string& terminal) {
  std::vector<ReportRun> runs;
  nlohmann::json all = nlohmann::json::array();
  for (const CaseResult& r : results) {
    runs.push_back(r.run);
    all.push_back(ToJson(r.run));
  }
  method.runs = runs.size();
  WrittenReport written;
  written.runs = runs.size();
  written.claims = ComputeClaims(runs, method.claim_options);
  const std::vector<RobustnessRow> robustness = ComputeRobustness(runs);
  std::vector<PlotFiles> plots;
  if (!terminal.empty()) {
    // WritePlots draws into <folder>/plots: the staging folder holding plots/'s temporary
    plots = WritePlots(outputs.TemporaryOf("--out (plots/)").parent_path(), results, terminal);
  }
  for (const PlotFiles& p : plots) written.pictures += 1 + (p.st_png ? 1 : 0);
  outputs.Stream("--out (runs.json)") << all.dump(1) << "\n";
  outputs.Stream("--out (report.md)") << ReportMarkdown(method, written.claims, robustness, plots);
  return written;
}

void PrintVerdicts(const ClaimsReport& claims, std::ostream& out) {
  for (const ClaimRow& r : claims.claims) {
    out << r.id << "  " << ToString(r.verdict) << "  " << r.claim << ": " << r.why << "\n";
  }
}

}  // namespace ddp::twin
