#include "twin/report/report_manifest.h"

#include <map>

#include "planner/core/planning_problem.h"
#include "twin/io/fnv_hash.h"
#include "twin/io/number_format.h"
#include "twin/scenario/truth_text.h"
#include "twin/sweep/run_id.h"

namespace ddp::twin {

void AssignReportIds(std::vector<ReportCase>& cases) {
  std::map<std::string, std::string> hashes;  // scenario name (distinct) → content hash
  for (ReportCase& c : cases) {
    auto it = hashes.find(c.scenario.name);
    if (it == hashes.end()) {
      it = hashes.emplace(c.scenario.name, ScenarioContentHash(c.scenario)).first;
    }
    c.id = RunId({it->second, TruthText(c.scenario.TruthMap()), planner::ToString(c.planner),
                  c.seed_index, ToString(c.perturbation.kind), c.perturbation.level});
  }
}

std::string ReportManifestHash(const std::vector<ReportCase>& cases, const std::string& solver,
                               bool plots) {
  std::uint64_t h = Fnv1a64("ddplan report manifest 1\nsolver=" + solver +
                            "\nplots=" + (plots ? "yes" : "no") + "\n");
  for (const ReportCase& c : cases) h = Fnv1a64(c.id + "\n", h);
  return HexId(h);
}

void PrintReportManifest(const std::vector<ReportCase>& cases, const std::string& hash,
                         std::size_t manifest_runs, const ShardSpec& shard, std::ostream& out) {
  out << "# manifest " << hash << ": " << manifest_runs << " runs, shards of " << shard.count
      << "; listed: " << cases.size() << "\n"
      << "id\tscenario\ttruth\tplanner\tseed_index\tperturbation\tlevel\tshard\n";
  for (const ReportCase& c : cases) {
    out << c.id << "\t" << c.scenario.name << "\t" << TruthText(c.scenario.TruthMap()) << "\t"
        << planner::ToString(c.planner) << "\t" << c.seed_index << "\t"
        << ToString(c.perturbation.kind) << "\t" << FormatGeneral(c.perturbation.level) << "\t"
        << c.group % static_cast<std::size_t>(shard.count) << "\n";
  }
}

}  // namespace ddp::twin
