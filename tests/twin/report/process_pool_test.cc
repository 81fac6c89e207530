// The process pool of `twin report` (twin/report/process_pool.h): results in job order whatever
// the parallelism, each job in its own process, failures reported with the job's message.

#include "twin/report/process_pool.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>
#include <string>

namespace ddp::twin {
namespace {

std::string Square(size_t i) { return std::to_string(i * i); }

TEST(ProcessPool, ResultsComeBackInJobOrderAtAnyParallelism) {
  const std::vector<std::string> serial = RunJobs(23, 1, Square);
  for (int jobs : {2, 3, 8, 40}) EXPECT_EQ(RunJobs(23, jobs, Square), serial) << jobs;
  EXPECT_EQ(serial[7], "49");
  EXPECT_TRUE(RunJobs(0, 4, Square).empty());
}

TEST(ProcessPool, ParallelJobsRunInTheirOwnProcesses) {
  // state a job changes never reaches another job or the caller
  static int counter = 0;
  const std::vector<std::string> pids = RunJobs(6, 3, [](size_t) {
    ++counter;
    return std::to_string(::getpid()) + ":" + std::to_string(counter);
  });
  for (const std::string& p : pids) EXPECT_EQ(p.substr(p.find(':')), ":1");
  EXPECT_EQ(counter, 0);
}

TEST(ProcessPool, LongResultsArriveWhole) {
  const std::vector<std::string> r =
      RunJobs(3, 2, [](size_t i) { return std::string(300000 + i, static_cast<char>('a' + i)); });
  EXPECT_EQ(r[2].size(), 300002u);
  EXPECT_EQ(r[2].back(), 'c');
}

TEST(ProcessPool, AFailingJobStopsThePoolWithItsMessage) {
  size_t done = 0;
  const auto work = [](size_t i) -> std::string {
    if (i == 4) throw std::invalid_argument("job four is bad");
    return "ok";
  };
  try {
    RunJobs(9, 2, work, [&done](size_t) { ++done; });
    FAIL() << "no exception";
  } catch (const ChildJobError& e) {
    EXPECT_STREQ(e.what(), "job four is bad");
  }
  EXPECT_LT(done, 9u);
  // serially the job's own exception comes through
  EXPECT_THROW(RunJobs(9, 1, work), std::invalid_argument);
  // a child that dies without a word
  EXPECT_THROW(RunJobs(2, 2, [](size_t) -> std::string { ::_exit(7); }), ChildJobError);
}

// the exit status a child's failure would have in-process comes back with it (issue 18: a
// physics blow-up was 4 with one job and 1 with two); an internal error is 70 both ways
TEST(ProcessPool, AChildsFailureKeepsTheStatusItsReportGives) {
  const JobFailureReport classify = [] {
    try {
      throw;
    } catch (const std::logic_error& e) {
      return planner::ExitReport{planner::kExitInternalError, std::string("bug: ") + e.what()};
    } catch (const std::exception& e) {
      return planner::ExitReport{4, e.what()};
    }
  };
  const auto physics = [](size_t i) -> std::string {
    if (i == 1) throw std::runtime_error("unstable");
    return "ok";
  };
  const auto bug = [](size_t i) -> std::string {
    if (i == 2) throw std::logic_error("broken invariant");
    return "ok";
  };
  try {
    RunJobs(3, 2, physics, {}, classify);
    FAIL() << "no exception";
  } catch (const ChildJobError& e) {
    EXPECT_EQ(e.status(), 4);
    EXPECT_STREQ(e.what(), "unstable");
  }
  try {
    RunJobs(3, 2, bug, {}, classify);
    FAIL() << "no exception";
  } catch (const ChildJobError& e) {
    EXPECT_EQ(e.status(), planner::kExitInternalError);
    EXPECT_STREQ(e.what(), "bug: broken invariant");
  }
  // without a report: status 1 and the message
  try {
    RunJobs(3, 2, physics);
    FAIL() << "no exception";
  } catch (const ChildJobError& e) {
    EXPECT_EQ(e.status(), 1);
  }
}

// a stop signal's check throws in the parent: every running child is killed and reaped
TEST(ProcessPool, ACheckThatThrowsStopsAndReapsEveryChild) {
  int calls = 0;
  const auto check = [&calls] {
    if (++calls > 3) throw std::runtime_error("stop");
  };
  const auto sleeper = [](size_t) -> std::string {
    ::sleep(30);  // killed long before
    return "late";
  };
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(RunJobs(4, 2, sleeper, {}, {}, check), std::runtime_error);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  // no child left to wait for: every one was reaped
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
  // serially the check comes before each job
  calls = 0;
  size_t ran = 0;
  EXPECT_THROW(RunJobs(
                   9, 1, [&ran](size_t) { return std::to_string(++ran); }, {}, {}, check),
               std::runtime_error);
  EXPECT_EQ(ran, 3u);
}

}  // namespace
}  // namespace ddp::twin
