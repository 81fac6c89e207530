// The process pool of `twin report` (twin/report/process_pool.h): results in job order whatever
// the parallelism, each job in its own process, failures reported with the job's message.

#include "twin/report/process_pool.h"

#include <gtest/gtest.h>
#include <unistd.h>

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

}  // namespace
}  // namespace ddp::twin
