// The exception → exit status mapping of `plan` and `twin` (planner/io/exit_status.h): bad input
// exits 2 with its own message; a std::logic_error that is not bad input (a precondition inside
// a library) is a bug, exits 70 and says so; any other failure exits 1.

#include "planner/io/exit_status.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

#include "planner/core/input_error.h"
#include "planner/core/problem_validation.h"
#include "planner/qp/qp_registry.h"

namespace ddp::planner {
namespace {

template <typename F>
ExitReport ReportOf(F throwing) {
  try {
    throwing();
  } catch (...) {
    return ReportCurrentException();
  }
  ADD_FAILURE() << "nothing was thrown";
  return {};
}

TEST(ExitStatusTest, InputErrorIsBadInputWithItsMessage) {
  const ExitReport r = ReportOf([] { throw InputError("--shard 3/2: expected I/N"); });
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_EQ(r.message, "--shard 3/2: expected I/N");
}

TEST(ExitStatusTest, ValidationErrorIsBadInput) {
  Limits limits;
  limits.v_max = -1.0;
  const ExitReport r = ReportOf([&] { ValidateLimits(limits); });
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_EQ(r.message.rfind("v_max: ", 0), 0u) << r.message;
}

TEST(ExitStatusTest, AnUnknownSolverNameIsBadInput) {
  const ExitReport r = ReportOf([] { MakeQpSolver("no-such-backend"); });
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_EQ(r.message.rfind("unknown QP solver 'no-such-backend'", 0), 0u) << r.message;
}

TEST(ExitStatusTest, ALibraryPreconditionIsAnInternalError) {
  // what every std::invalid_argument mapped to 2 before: a bug reads as the user's mistake
  const ExitReport r = ReportOf([] { throw std::invalid_argument("agent pose is not finite"); });
  EXPECT_EQ(r.status, kExitInternalError);
  EXPECT_EQ(r.message,
            "internal error: agent pose is not finite (a bug in ddplan; please report it with the "
            "command line)");
  EXPECT_EQ(ReportOf([] { throw std::out_of_range("agent index 3"); }).status, kExitInternalError);
  EXPECT_EQ(ReportOf([] { throw std::logic_error("not begun"); }).status, kExitInternalError);
}

TEST(ExitStatusTest, AnExceptionThatIsNotStdIsAnInternalError) {
  const ExitReport r = ReportOf([] { throw 42; });
  EXPECT_EQ(r.status, kExitInternalError);
  EXPECT_NE(r.message.find("internal error: "), std::string::npos);
  EXPECT_NE(r.message.find("(a bug in ddplan; please report it with the command line)"),
            std::string::npos);
}

TEST(ExitStatusTest, ARuntimeFailureIsAFailureWithItsMessage) {
  const ExitReport r = ReportOf([] { throw std::runtime_error("--json out.json: disk full"); });
  EXPECT_EQ(r.status, kExitFailure);
  EXPECT_EQ(r.message, "--json out.json: disk full");
  EXPECT_EQ(ReportOf([] { throw std::bad_alloc(); }).status, kExitFailure);
}

TEST(ExitStatusTest, TheStatusesDiffer) {
  EXPECT_NE(kExitInternalError, kExitBadInput);
  EXPECT_NE(kExitInternalError, kExitFailure);
  EXPECT_GT(kExitInternalError, 4);  // twin's 3 (link lost) and 4 (physics) stay theirs
}

}  // namespace
}  // namespace ddp::planner
