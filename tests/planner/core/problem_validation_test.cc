// The one validation of problems, limits and weights: every range and size limit of
// problem_validation.h and input_limits.h, just inside accepted and just outside rejected
// naming the field (paths relative to the object validated).

#include "planner/core/problem_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "planner/core/input_limits.h"

namespace ddp::planner {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

PlanningProblem Good() {
  PlanningProblem p;
  p.ego = {0.0, 1.5, 0.0};
  Future a;
  a.name = "a";
  a.probability = 0.5;
  Future b;
  b.name = "b";
  b.probability = 0.5;
  b.obstacles.push_back(StObstacle::Rectangle("ped", 1.0, 3.0, 4.0, 5.0));
  b.obstacles.push_back({"car", {{0.0, 20.0, 20.6}, {3.0, 24.5, 25.1}}});
  p.futures = {a, b};
  return p;
}

// Runs `check`, expects a ValidationError naming exactly `field`.
void ExpectRejected(const std::function<void()>& check, const std::string& field) {
  try {
    check();
    ADD_FAILURE() << "accepted; expected a ValidationError for " << field;
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(std::string(e.what()), e.field() + ": " + e.reason());
  }
}

void ExpectProblemRejected(const PlanningProblem& p, const std::string& field) {
  ExpectRejected([&] { ValidateProblem(p); }, field);
}

TEST(ProblemValidationTest, AcceptsTheDefaultsAndAGoodProblem) {
  EXPECT_NO_THROW(ValidateLimits(Limits{}));
  EXPECT_NO_THROW(ValidateWeights(Weights{}));
  EXPECT_NO_THROW(ValidateProblem(Good()));
}

TEST(ProblemValidationTest, LimitsInsideAndOutsideTheirRanges) {
  struct Case {
    double Limits::*member;
    const char* field;
    double inside, outside;
  };
  const Case cases[] = {
      {&Limits::v_max, "v_max", kMaxSpeed, std::nextafter(kMaxSpeed, kInf)},
      {&Limits::v_max, "v_max", 1e-9, 0.0},
      {&Limits::a_min, "a_min", -kMaxAcceleration, std::nextafter(-kMaxAcceleration, -kInf)},
      {&Limits::a_min, "a_min", -1e-9, 0.0},
      {&Limits::a_max, "a_max", kMaxAcceleration, 1e300},
      {&Limits::a_max, "a_max", 1e-9, -1.0},
      {&Limits::j_min, "j_min", -kMaxJerk, -1e3 - 1e-9},
      {&Limits::j_min, "j_min", -1e-9, 0.0},
      {&Limits::j_max, "j_max", kMaxJerk, 1000.001},
      {&Limits::j_max, "j_max", 1e-9, 0.0},
  };
  for (const Case& c : cases) {
    Limits l;
    l.*c.member = c.inside;
    EXPECT_NO_THROW(ValidateLimits(l)) << c.field << " " << c.inside;
    l.*c.member = c.outside;
    ExpectRejected([&] { ValidateLimits(l); }, c.field);
    for (double bad : {kNan, kInf, -kInf}) {
      l.*c.member = bad;
      ExpectRejected([&] { ValidateLimits(l); }, c.field);
    }
  }
}

TEST(ProblemValidationTest, WeightsInsideAndOutsideTheirRanges) {
  struct Case {
    double Weights::*member;
    const char* field;
    double inside, outside;
  };
  const Case cases[] = {
      {&Weights::v_ref, "v_ref", 0.0, -1e-9},      {&Weights::v_ref, "v_ref", kMaxSpeed, 31.0},
      {&Weights::w_v, "w_v", 0.0, -1e-9},          {&Weights::w_v, "w_v", kMaxWeight, 1e4 + 1},
      {&Weights::w_a, "w_a", 0.0, -1e-9},          {&Weights::w_a, "w_a", kMaxWeight, 1e300},
      {&Weights::w_j, "w_j", kMinJerkWeight, 0.0}, {&Weights::w_j, "w_j", kMaxWeight, 1e5},
      {&Weights::w_s, "w_s", 0.0, -0.1},           {&Weights::w_s, "w_s", kMaxWeight, 1e4 + 1},
  };
  for (const Case& c : cases) {
    Weights w;
    w.*c.member = c.inside;
    EXPECT_NO_THROW(ValidateWeights(w)) << c.field << " " << c.inside;
    w.*c.member = c.outside;
    ExpectRejected([&] { ValidateWeights(w); }, c.field);
    w.*c.member = kNan;
    ExpectRejected([&] { ValidateWeights(w); }, c.field);
  }
}

TEST(ProblemValidationTest, ProblemPrefixesLimitsAndWeights) {
  PlanningProblem p = Good();
  p.limits.v_max = 1e300;  // what the twin accepted (issue #12)
  ExpectProblemRejected(p, "limits.v_max");
  p = Good();
  p.weights.w_j = 0.0;
  ExpectProblemRejected(p, "weights.w_j");
}

TEST(ProblemValidationTest, HorizonAndEgo) {
  PlanningProblem p = Good();
  p.horizon.dt = kMinDt;
  EXPECT_NO_THROW(ValidateProblem(p));
  p.horizon.dt = kMaxDt;
  EXPECT_NO_THROW(ValidateProblem(p));
  for (double dt : {0.0, -0.1, 1e-4, 1.5, kNan}) {
    p.horizon.dt = dt;
    ExpectProblemRejected(p, "dt");
  }
  p = Good();
  p.horizon.steps = kMaxSteps;
  EXPECT_NO_THROW(ValidateProblem(p));
  for (int n : {0, -1, kMaxSteps + 1}) {
    p.horizon.steps = n;
    ExpectProblemRejected(p, "steps");
  }
  p = Good();
  p.ego = {kMaxMagnitude, kMaxInitialSpeed, -kMaxInitialAccel};
  EXPECT_NO_THROW(ValidateProblem(p));
  p.ego.s = 1.0000001e12;
  ExpectProblemRejected(p, "ego.s");
  p = Good();
  p.ego.v = -1e-9;
  ExpectProblemRejected(p, "ego.v");
  p.ego.v = kMaxInitialSpeed + 1;
  ExpectProblemRejected(p, "ego.v");
  p = Good();
  p.ego.a = kNan;
  ExpectProblemRejected(p, "ego.a");
}

TEST(ProblemValidationTest, DecisionTimes) {
  PlanningProblem p = Good();
  p.decision.reveal_time = kInf;  // the default: "the horizon"
  EXPECT_NO_THROW(ValidateProblem(p));
  p.decision.reveal_time = -0.1;
  ExpectProblemRejected(p, "decision.reveal_time");
  p.decision.reveal_time = kNan;
  ExpectProblemRejected(p, "decision.reveal_time");
  p = Good();
  p.decision.mode = DecisionConfig::Mode::kFixed;
  p.decision.t_d = 0.0;
  EXPECT_NO_THROW(ValidateProblem(p));
  p.decision.t_d = kInf;
  ExpectProblemRejected(p, "decision.t_d");
}

TEST(ProblemValidationTest, FuturesAndProbabilities) {
  PlanningProblem p = Good();
  p.futures.clear();
  ExpectProblemRejected(p, "futures");
  p = Good();
  p.futures[0].probability = 0.7;
  ExpectProblemRejected(p, "futures");  // sums to 1.2
  p.futures[0].probability = 1.2;
  ExpectProblemRejected(p, "futures[0].probability");
  p.futures[0].probability = kNan;
  ExpectProblemRejected(p, "futures[0].probability");
  // the count limit: kMaxFutures accepted, one more rejected
  p = Good();
  p.futures.assign(kMaxFutures, p.futures[1]);
  for (Future& f : p.futures) f.probability = 1.0 / kMaxFutures;
  EXPECT_NO_THROW(ValidateProblem(p));
  p.futures.push_back(p.futures.back());
  ExpectProblemRejected(p, "futures");
  // the QP's size: futures × steps
  p.futures.pop_back();
  p.horizon.steps = kMaxFutureSteps / kMaxFutures;
  EXPECT_NO_THROW(ValidateProblem(p));
  p.horizon.steps += 1;
  ExpectProblemRejected(p, "futures");
}

TEST(ProblemValidationTest, Obstacles) {
  PlanningProblem p = Good();
  p.futures[1].obstacles[1].samples[0].s_lo = 21.0;  // above s_hi
  ExpectProblemRejected(p, "futures[1].obstacles[1].samples[0].s_lo");
  p = Good();
  p.futures[1].obstacles[1].samples[1].t = 0.0;
  ExpectProblemRejected(p, "futures[1].obstacles[1].samples[1].t");
  p = Good();
  p.futures[1].obstacles[1].samples[1].s_hi = kInf;
  ExpectProblemRejected(p, "futures[1].obstacles[1].samples[1].s_hi");
  p = Good();
  p.futures[1].obstacles[0].samples.clear();
  ExpectProblemRejected(p, "futures[1].obstacles[0].samples");
  p = Good();
  p.futures[1].obstacles[0].samples[0].t = -2e12;
  ExpectProblemRejected(p, "futures[1].obstacles[0].samples[0].t");
}

TEST(ProblemValidationTest, SizeLimitsInsideAndOutside) {
  PlanningProblem p = Good();
  StObstacle band{"long", {}};
  for (int i = 0; i < kMaxSamplesPerBand; ++i) band.samples.push_back({0.01 * i, 1.0, 2.0});
  p.futures[1].obstacles = {band};
  EXPECT_NO_THROW(ValidateProblem(p));
  p.futures[1].obstacles[0].samples.push_back({1e6, 1.0, 2.0});
  ExpectProblemRejected(p, "futures[1].obstacles[0].samples");

  p = Good();
  p.futures[1].obstacles.assign(kMaxObstaclesPerFuture, StObstacle::Rectangle("x", 1, 2, 3, 4));
  EXPECT_NO_THROW(ValidateProblem(p));
  p.futures[1].obstacles.push_back(p.futures[1].obstacles.back());
  ExpectProblemRejected(p, "futures[1].obstacles");

  // all futures together: kMaxObstaclesTotal accepted, one more rejected at the future that
  // crosses the limit
  p = Good();
  const int per = kMaxObstaclesPerFuture;
  const int m = kMaxObstaclesTotal / per;
  p.futures.assign(m, p.futures[1]);
  for (Future& f : p.futures) {
    f.probability = 1.0 / m;
    f.obstacles.assign(per, StObstacle::Rectangle("x", 1, 2, 3, 4));
  }
  EXPECT_NO_THROW(ValidateProblem(p));
  p.futures.back().obstacles.push_back(p.futures.back().obstacles.back());
  ExpectProblemRejected(p, "futures[" + std::to_string(m - 1) + "].obstacles");
}

TEST(ProblemValidationTest, WithinPrefixesTheField) {
  const ValidationError e("v_max", "must be in (0, 30]");
  const ValidationError w = e.Within("ego.limits");
  EXPECT_EQ(w.field(), "ego.limits.v_max");
  EXPECT_EQ(w.reason(), e.reason());
  EXPECT_STREQ(w.what(), "ego.limits.v_max: must be in (0, 30]");
}

}  // namespace
}  // namespace ddp::planner
