// The claims report's throughput (README "Numbers"): the report's runs of the shipped
// scenarios (models/scenarios/*.yaml, one seed, unperturbed, seed 0 traced for the plots as
// `twin report` does), run as `twin report --jobs 1` runs them (in the process,
// report/in_process) and as the process pool runs them (a fork per run, the result sent back
// as JSON, report/pool/jobs:J). runs_per_cpu_s counts the CPU time of the process and of
// every child it reaped (getrusage), so it is runs per second per core whatever the machine's
// other load; runs_per_s is wall time; faults_per_run the minor page faults a run costs.
// pool/empty_job is the pool's cost alone: a fork, a
// pipe and a reap per job that only returns a result-sized string.
//   build/bin/twin_bench --benchmark_filter='report/|pool/'

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "twin/io/model_paths.h"
#include "twin/report/process_pool.h"
#include "twin/report/report_case.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

// CPU seconds (user + system) and page faults served without I/O (a page first touched, a
// copy-on-write page) of this process and its reaped children.
struct Usage {
  double cpu_s = 0.0;
  double minor_faults = 0.0;
};

Usage UsageNow() {
  Usage total;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    total.cpu_s += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                   1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    total.minor_faults += static_cast<double>(u.ru_minflt);
  }
  return total;
}

const std::vector<ReportCase>& ShippedCases() {
  static const std::vector<ReportCase> cases = [] {
    const fs::path models = ModelsDir();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(models / "scenarios")) {
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    std::vector<Scenario> scenarios;
    for (const fs::path& f : files) scenarios.push_back(LoadScenario(f, models));
    return EnumerateReport(scenarios, 1, {});
  }();
  return cases;
}

// Times `body` (which makes `runs` runs) per iteration, with the counters of the file comment.
template <typename Body>
void Measure(benchmark::State& state, size_t runs, const Body& body) {
  double cpu = 0.0, faults = 0.0, wall = 0.0;
  size_t made = 0;
  for (auto _ : state) {
    const Usage before = UsageNow();
    const auto wall0 = std::chrono::steady_clock::now();
    body();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const Usage after = UsageNow();
    cpu += after.cpu_s - before.cpu_s;
    faults += after.minor_faults - before.minor_faults;
    made += runs;
  }
  state.counters["runs"] = static_cast<double>(made);
  state.counters["runs_per_cpu_s"] = static_cast<double>(made) / cpu;
  state.counters["faults_per_run"] = faults / static_cast<double>(made);
  state.counters["runs_per_s"] = static_cast<double>(made) / wall;
}

// The report benchmarks' settings: one pass over the 30 runs (a few seconds), timed by the
// wall clock (the pool's work is in its children); `jobs` the pool's --jobs, where it has one.
void OnePass(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}

void WithJobs(benchmark::internal::Benchmark* b) { OnePass(b->ArgName("jobs")->Arg(2)); }

void BM_ReportInProcess(benchmark::State& state) {
  const std::vector<ReportCase>& cases = ShippedCases();
  const fs::path models = ModelsDir();
  Measure(state, cases.size(), [&] {
    for (const ReportCase& c : cases) benchmark::DoNotOptimize(RunReportCase(c, models, ""));
  });
}
BENCHMARK(BM_ReportInProcess)->Name("report/in_process")->Apply(OnePass);

void BM_ReportPool(benchmark::State& state) {
  const std::vector<ReportCase>& cases = ShippedCases();
  const fs::path models = ModelsDir();
  const int jobs = static_cast<int>(state.range(0));
  double bytes = 0.0;
  Measure(state, cases.size(), [&] {
    // what twin report's RunCases does with --jobs J > 1
    const std::vector<std::string> results = RunJobs(cases.size(), jobs, [&](size_t i) {
      return ToJson(RunReportCase(cases[i], models, "")).dump();
    });
    for (const std::string& r : results) bytes += static_cast<double>(r.size());
  });
  state.counters["json_bytes_per_run"] = bytes / state.counters["runs"];
}
BENCHMARK(BM_ReportPool)->Name("report/pool")->Apply(WithJobs);

// The cheap cut of the fork's cost, measured but not what the report does: a fork per worker
// rather than per run, each worker running every J-th case in its process (as --jobs 1 runs
// them all in one) and sending its results back together.
void BM_ReportForkPerWorker(benchmark::State& state) {
  const std::vector<ReportCase>& cases = ShippedCases();
  const fs::path models = ModelsDir();
  const auto jobs = static_cast<size_t>(state.range(0));
  Measure(state, cases.size(), [&] {
    benchmark::DoNotOptimize(RunJobs(jobs, static_cast<int>(jobs), [&](size_t worker) {
      std::string results;
      for (size_t i = worker; i < cases.size(); i += jobs) {
        results += ToJson(RunReportCase(cases[i], models, "")).dump() + "\n";
      }
      return results;
    }));
  });
}
BENCHMARK(BM_ReportForkPerWorker)->Name("report/fork_per_worker")->Apply(WithJobs);

void BM_PoolEmptyJob(benchmark::State& state) {
  ShippedCases();  // the parent holds what a report's parent holds when it forks
  std::string result(static_cast<size_t>(state.range(0)), 'x');  // copied into each job
  constexpr size_t kJobs = 64;
  Measure(state, kJobs,
          [&] { benchmark::DoNotOptimize(RunJobs(kJobs, 2, [&](size_t) { return result; })); });
  state.counters["cpu_ms_per_job"] = 1e3 / state.counters["runs_per_cpu_s"];
}
// results of about the size report/pool's json_bytes_per_run measures, and larger
BENCHMARK(BM_PoolEmptyJob)
    ->Name("pool/empty_job")
    ->ArgName("bytes")
    ->Arg(1 << 10)
    ->Arg(64 << 10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace ddp::twin
