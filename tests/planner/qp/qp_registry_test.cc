#include "planner/qp/qp_registry.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::planner {
namespace {

// A backend that only has a name: the registry never solves.
class NamedSolver final : public QpSolver {
 public:
  explicit NamedSolver(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  QpSolution Solve(const MultiFutureQp& /*problem*/) override { return {}; }

 private:
  std::string name_;
};

QpSolverFactory Named(const std::string& name) {
  return [name] { return std::make_unique<NamedSolver>(name); };
}

TEST(QpRegistryTest, TheDefaultComesFirstAndEmptyMeansIt) {
  const std::vector<std::string> names = QpSolverNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), kDefaultQpSolver);
  EXPECT_EQ(DefaultQpSolverName(), kDefaultQpSolver);
  EXPECT_EQ(MakeQpSolver("")->name(), kDefaultQpSolver);
}

TEST(QpRegistryTest, EachCallMakesAFreshInstance) {
  const std::unique_ptr<QpSolver> a = MakeQpSolver(kDefaultQpSolver);
  const std::unique_ptr<QpSolver> b = MakeQpSolver(kDefaultQpSolver);
  EXPECT_NE(a.get(), b.get());
}

TEST(QpRegistryTest, AnUnknownNameListsTheValidOnes) {
  std::string valid;
  for (const std::string& n : QpSolverNames()) valid += (valid.empty() ? "" : ", ") + n;
  try {
    MakeQpSolver("no_such_backend");
    FAIL() << "accepted an unknown backend";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown QP solver 'no_such_backend' (valid: " + valid + ")");
  }
}

TEST(QpRegistryTest, ANameIsRegisteredOnce) {
  EXPECT_THROW(RegisterQpSolver(kDefaultQpSolver, Named("impostor")), std::logic_error);
  // the first registration stands
  EXPECT_EQ(MakeQpSolver(kDefaultQpSolver)->name(), kDefaultQpSolver);
}

// Registration is permanent for the process: it runs in a child (a death test's fork), so the
// other tests of this binary, which go through every registered backend, see only real ones.
TEST(QpRegistryTest, RegisteredBackendsAreListedAfterTheDefaultByName) {
  EXPECT_EXIT(
      {
        const std::vector<std::string> before = QpSolverNames();
        const bool ok = RegisterQpSolver("zz_test", Named("zz_test")) &&
                        RegisterQpSolver("aa_test", Named("aa_test"));
        const std::vector<std::string> after = QpSolverNames();
        bool ordered = ok && after.size() == before.size() + 2 && after[0] == kDefaultQpSolver;
        for (size_t i = 2; ordered && i < after.size(); ++i) ordered = after[i - 1] < after[i];
        ordered = ordered && MakeQpSolver("aa_test")->name() == "aa_test" &&
                  MakeQpSolver("zz_test")->name() == "zz_test" &&
                  DefaultQpSolverName() == kDefaultQpSolver;
        std::exit(ordered ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace ddp::planner
