#include "planner/predict/prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// FORMATS.md §3: the pedestrian walks along the kerb and may turn to cross at x = 4.5.
AgentMotion WalksOn() {
  return AgentMotion(Path({{0.0, 1.2}, {6.0, 1.2}, {12.0, 1.2}}), SpeedProfile::Constant(0.7));
}
AgentMotion Crosses() {
  return AgentMotion(Path({{0.0, 1.2}, {4.5, 1.2}, {5.0, 0.7}, {5.0, -2.0}}),
                     SpeedProfile::Constant(0.7));
}
AgentBelief Pedestrian(PredictionParams params) {
  return AgentBelief("ped", {{"walks_on", 0.8, WalksOn()}, {"crosses", 0.2, Crosses()}}, params);
}
// the paths share the kerb up to arc 4.5, i.e. until t = 4.5 / 0.7
constexpr double kDivergence = 4.5 / 0.7;

AgentObservation Observe(const AgentMotion& truth, double t, std::mt19937* rng = nullptr,
                         double noise = 0.0) {
  const Pose2 p = truth.PoseAt(t);
  AgentObservation o{t, p.x, p.y, truth.SpeedAt(t)};
  if (rng != nullptr) {
    std::normal_distribution<double> n(0.0, noise);
    o.x += n(*rng);
    o.y += n(*rng);
  }
  return o;
}

PredictionParams Noisy() {
  PredictionParams p;
  p.observation_noise = 0.1;
  return p;
}

TEST(PredictionTest, BeliefStaysPutWhileTheHypothesesCoincide) {
  AgentBelief belief = Pedestrian(Noisy());
  std::mt19937 rng(7);
  // each hypothesis predicts from the track's projection onto its own route: within a few σ
  // of the fork (0.7 m at σ = 0.1) a noisy position projects differently onto the two
  for (int k = 0; k * 0.1 < kDivergence - 1.0; ++k) {
    belief.Update(Observe(Crosses(), k * 0.1, &rng, 0.1));
    ASSERT_NEAR(belief.probabilities()[0], 0.8, 1e-12) << "t = " << k * 0.1;
    ASSERT_NEAR(belief.probabilities()[1], 0.2, 1e-12) << "t = " << k * 0.1;
  }
}

// First observation time at which the truth's posterior exceeds 0.99 and stays above it.
double ConvergenceTime(const AgentMotion& truth, int truth_index, int seed, double noise) {
  PredictionParams params;
  params.observation_noise = noise;
  AgentBelief belief = Pedestrian(params);
  std::mt19937 rng(seed);
  double converged = kInf;
  for (int k = 0; k <= 120; ++k) {
    const double t = k * 0.1;
    belief.Update(noise > 0 ? Observe(truth, t, &rng, noise) : Observe(truth, t));
    if (belief.probabilities()[truth_index] > 0.99) {
      if (converged == kInf) converged = t;
    } else {
      converged = kInf;
    }
  }
  return converged;
}

TEST(PredictionTest, ConvergesToTheTruthSoonAfterDivergence) {
  // noise-free: σ = model_error = 0.05, the gap grows at 0.54 m/s
  const double crosses = ConvergenceTime(Crosses(), 1, 0, 0.0);
  EXPECT_GT(crosses, kDivergence);
  EXPECT_LT(crosses, kDivergence + 0.35);
  const double walks_on = ConvergenceTime(WalksOn(), 0, 0, 0.0);
  EXPECT_GT(walks_on, kDivergence);
  EXPECT_LT(walks_on, kDivergence + 0.35);
}

TEST(PredictionTest, ConvergesUnderSeededObservationNoise) {
  for (int seed = 1; seed <= 20; ++seed) {
    const double t = ConvergenceTime(Crosses(), 1, seed, 0.1);
    EXPECT_GT(t, kDivergence) << "seed " << seed;
    EXPECT_LT(t, kDivergence + 1.0) << "seed " << seed;  // within ten 10 Hz observations
    EXPECT_LT(ConvergenceTime(WalksOn(), 0, seed, 0.1), kDivergence + 1.0) << "seed " << seed;
  }
}

TEST(PredictionTest, FarOffObservationsDoNotUnderflow) {
  AgentBelief belief = Pedestrian(PredictionParams{});
  belief.Update({8.0, 500.0, 500.0, 0.0});  // every linear-space likelihood is exp(-1e8)
  const std::vector<double>& p = belief.probabilities();
  EXPECT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]));
  EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);
  EXPECT_GE(std::min(p[0], p[1]), 0.5e-9);
}

TEST(PredictionTest, FlooredHypothesisCanComeBack) {
  const SpeedProfile still = SpeedProfile::Constant(0.0);
  AgentBelief belief("box", {{"here", 0.5, AgentMotion(Path({{0, 0}, {1, 0}}), still)},
                             {"there", 0.5, AgentMotion(Path({{3, 0}, {4, 0}}), still)}});
  for (int k = 0; k < 50; ++k) belief.Update({0.1 * k, 3.0, 0.0, 0.0});
  EXPECT_LT(belief.probabilities()[0], 1.1e-9);
  EXPECT_GT(belief.probabilities()[0], 0.9e-9);
  int k = 50;
  while (belief.probabilities()[0] < 0.99 && k < 60) belief.Update({0.1 * k++, 0.0, 0.0, 0.0});
  EXPECT_GT(belief.probabilities()[0], 0.99);
  EXPECT_LE(k, 52);  // a 3 m miss is worth 1800 nats: one observation suffices
}

// An agent standing at (x, y): its position is the same under every speed profile.
AgentMotion StandsAt(double x, double y) {
  return AgentMotion(Path({{x, y}, {x + 1.0, y}}), SpeedProfile::Constant(0.0));
}

// One update is Bayes' rule in closed form: p_i ∝ prior_i · exp(−d_i² / 2σ²).
TEST(PredictionTest, OneUpdateIsTheClosedFormPosterior) {
  PredictionParams params;
  params.observation_noise = 0.1;
  params.model_error = 0.05;
  const double priors[3] = {0.5, 0.3, 0.2};
  const Point2 at[3] = {{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.2}};
  AgentBelief belief("a",
                     {{"h0", priors[0], StandsAt(at[0].x(), at[0].y())},
                      {"h1", priors[1], StandsAt(at[1].x(), at[1].y())},
                      {"h2", priors[2], StandsAt(at[2].x(), at[2].y())}},
                     params);
  const Point2 z(0.05, 0.07);
  belief.Update({1.0, z.x(), z.y(), 0.0});
  const double var = 0.1 * 0.1 + 0.05 * 0.05;
  double w[3], sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    w[i] = priors[i] * std::exp(-(z - at[i]).squaredNorm() / (2.0 * var));
    sum += w[i];
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(belief.probabilities()[i], w[i] / sum, 1e-12) << i;
}

// The floor applies to the normalised posterior: a hypothesis the observation rules out keeps
// exactly probability_floor (then renormalised), whatever the others' likelihoods were.
TEST(PredictionTest, ARuledOutHypothesisKeepsExactlyTheFloor) {
  PredictionParams params;
  params.probability_floor = 1e-9;
  AgentBelief belief("a",
                     {{"here", 0.4, StandsAt(0.0, 0.0)},
                      {"also_here", 0.4, StandsAt(0.0, 0.0)},
                      {"far", 0.2, StandsAt(3.0, 0.0)}},
                     params);
  belief.Update({1.0, 0.0, 0.0, 0.0});  // "far" is 60 σ off: its likelihood is e^−1800
  const double total = 1.0 + params.probability_floor;
  EXPECT_NEAR(belief.probabilities()[0], 0.5 / total, 1e-15);
  EXPECT_NEAR(belief.probabilities()[1], 0.5 / total, 1e-15);
  EXPECT_NEAR(belief.probabilities()[2], params.probability_floor / total, 1e-18);
}

TEST(PredictionTest, PredictionStartsAtTheProjectedPositionOfALateAgent) {
  AgentBelief belief = Pedestrian(Noisy());
  belief.Update({3.0, 1.4, 1.25, 0.7});  // its script says x = 2.1 by now
  const std::vector<TimedPose> walk = belief.Predict(0, 3.0, {0.5, 40});
  ASSERT_EQ(walk.size(), 41u);
  EXPECT_DOUBLE_EQ(walk[0].t, 0.0);
  EXPECT_NEAR(walk[0].pose.x, 1.4, 1e-12);
  EXPECT_NEAR(walk[0].pose.y, 1.2, 1e-12);  // snapped onto the route
  EXPECT_NEAR(walk[4].pose.x, 1.4 + 0.7 * 2.0, 1e-12);
  EXPECT_NEAR(walk[40].pose.x, 12.0, 1e-12);  // stopped at the route's end (arc 12)
  EXPECT_DOUBLE_EQ(walk[40].t, 20.0);
  const std::vector<TimedPose> cross = belief.Predict(1, 3.0, {0.5, 40});
  EXPECT_NEAR(cross[40].pose.x, 5.0, 1e-12);
  EXPECT_NEAR(cross[40].pose.y, -2.0, 1e-12);
  EXPECT_NEAR(cross[40].pose.heading, -M_PI / 2, 1e-12);
}

// The reveal-time rule and the likelihood agree: with the agent on one hypothesis, by the
// reveal time (less the reaction time) the observations have moved the log-odds by about
// separation_sigmas²/2, and well before it by much less.
TEST(PredictionTest, RevealTimeIsWhenTheLikelihoodHasToldThemApart) {
  PredictionParams params = Noisy();
  for (int truth = 0; truth < 2; ++truth) {
    const AgentMotion motion = truth == 0 ? WalksOn() : Crosses();
    AgentBelief belief = Pedestrian(params);
    belief.Update(Observe(motion, 0.0));
    const double reveal = belief.RevealTime(0.0, {0.1, 120});
    ASSERT_TRUE(std::isfinite(reveal)) << truth;
    EXPECT_GT(reveal, kDivergence) << truth;
    EXPECT_LT(reveal, kDivergence + 1.0) << truth;
    const double prior_odds = std::log(0.8 / 0.2);
    const auto evidence = [&] {
      const double odds = std::log(belief.probabilities()[0] / belief.probabilities()[1]);
      return truth == 0 ? odds - prior_odds : prior_odds - odds;
    };
    const double threshold = 0.5 * params.separation_sigmas * params.separation_sigmas;
    for (int k = 1; k * 0.1 <= reveal - params.reaction_time + 1e-9; ++k) {
      belief.Update(Observe(motion, k * 0.1));
      if (k * 0.1 < reveal - params.reaction_time - 0.5) {
        EXPECT_LT(evidence(), threshold) << truth << " t = " << k * 0.1;
      }
    }
    EXPECT_GT(evidence(), 0.5 * threshold) << truth;
  }
}

TEST(PredictionTest, RevealTimeFollowsALateAgent) {
  AgentBelief on_time = Pedestrian(Noisy());
  on_time.Update({0.0, 0.0, 1.2, 0.7});
  AgentBelief late = Pedestrian(Noisy());
  late.Update({3.0, 1.4, 1.2, 0.7});  // 2 s behind its script
  // revealed relative to where it is, not to its script's clock
  EXPECT_NEAR(late.RevealTime(3.0, {0.1, 120}), on_time.RevealTime(0.0, {0.1, 120}) - 2.0, 0.15);
  // too short a horizon: not revealed within it
  EXPECT_EQ(on_time.RevealTime(0.0, {0.1, 50}), kInf);
  // the reaction time is added to the separation
  PredictionParams slow = Noisy();
  slow.reaction_time = 0.5;
  AgentBelief slow_to_react = Pedestrian(slow);
  slow_to_react.Update({0.0, 0.0, 1.2, 0.7});
  EXPECT_NEAR(slow_to_react.RevealTime(0.0, {0.1, 120}), on_time.RevealTime(0.0, {0.1, 120}) + 0.4,
              1e-9);
  EXPECT_TRUE(late.Uncertain());
}

TEST(PredictionTest, RevealTimeIsSoonOnceApartAndZeroOnceCertain) {
  PredictionParams params = Noisy();
  params.min_probability = 0.0;  // keep both hypotheses in play whatever the posterior
  AgentBelief belief = Pedestrian(params);
  // at (5, 0.31), 0.9 m from the kerb route: told apart within a few observations
  belief.Update(Observe(Crosses(), 8.0));
  EXPECT_LE(belief.RevealTime(8.0, {0.1, 50}), 0.4 + 1e-9);

  AgentBelief settled("ped", {{"walks_on", 0.9999, WalksOn()}, {"crosses", 0.0001, Crosses()}});
  settled.Update({0.0, 0.0, 1.2, 0.7});
  EXPECT_FALSE(settled.Uncertain());
  EXPECT_EQ(settled.RevealTime(0.0, {0.1, 100}), 0.0);
  EXPECT_EQ(settled.MostProbable(), 0);
}

TEST(PredictionTest, JointFuturesAreTheProductOfTheAgents) {
  const AgentMotion road(Path({{0, 0}, {10, 0}}), SpeedProfile::Constant(1.0));
  const std::vector<AgentBelief> beliefs = {
      Pedestrian(PredictionParams{}),
      AgentBelief("car", {{"straight", 1.0, road}}),
      AgentBelief("bike", {{"a", 0.5, road}, {"b", 0.3, road}, {"c", 0.2, road}}),
  };
  const std::vector<JointFuture> futures = JointFutures(beliefs);
  ASSERT_EQ(futures.size(), 6u);
  EXPECT_EQ(futures[0].name, "ped=walks_on,car=straight,bike=a");
  EXPECT_EQ(futures[1].name, "ped=walks_on,car=straight,bike=b");
  EXPECT_EQ(futures[5].name, "ped=crosses,car=straight,bike=c");
  EXPECT_EQ(futures[5].hypotheses, (std::vector<int>{1, 0, 2}));
  EXPECT_NEAR(futures[1].probability, 0.8 * 0.3, 1e-9);
  double sum = 0.0;
  for (const JointFuture& f : futures) sum += f.probability;
  EXPECT_NEAR(sum, 1.0, 1e-12);

  const std::vector<JointFuture> none = JointFutures({});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].probability, 1.0);
}

TEST(PredictionTest, JointRevealIsTheEarliestAmongUncertainAgents) {
  PredictionParams params = Noisy();
  AgentBelief ped = Pedestrian(params);
  // a car that goes straight or turns left at x = 2
  const SpeedProfile one = SpeedProfile::Constant(1.0);
  AgentBelief car("car",
                  {{"straight", 0.5, AgentMotion(Path({{0, 0}, {10, 0}}), one)},
                   {"left", 0.5, AgentMotion(Path({{0, 0}, {2, 0}, {2, 5}}), one)}},
                  params);
  AgentBelief sure("truck",
                   {{"straight", 0.99999, AgentMotion(Path({{0, 0}, {10, 0}}), one)},
                    {"left", 0.00001, AgentMotion(Path({{0, 0}, {0.5, 0}, {0.5, 5}}), one)}},
                   params);
  for (AgentBelief* b : {&ped, &car, &sure}) {
    const Pose2 start = b->hypotheses()[0].motion.PoseAt(0.0);
    b->Update({0.0, start.x, start.y, 0.0});
  }
  const Horizon horizon{0.1, 100};
  const double car_reveal = car.RevealTime(0.0, horizon);
  EXPECT_GT(car_reveal, 2.0);
  EXPECT_LT(car_reveal, 3.0);
  EXPECT_LT(car_reveal, ped.RevealTime(0.0, horizon));
  // the certain truck would reveal sooner but carries no meaningful doubt
  EXPECT_LT(sure.RevealTime(0.0, horizon), car_reveal);
  EXPECT_EQ(JointRevealTime({ped, car, sure}, 0.0, horizon), car_reveal);
  EXPECT_EQ(JointRevealTime({ped, sure}, 0.0, horizon), ped.RevealTime(0.0, horizon));
  EXPECT_EQ(JointRevealTime({sure}, 0.0, horizon), 0.0);
  EXPECT_EQ(JointRevealTime({}, 0.0, horizon), 0.0);
}

TEST(PredictionTest, RejectsBadInput) {
  EXPECT_THROW(AgentBelief("ped", {}), std::invalid_argument);
  EXPECT_THROW(AgentBelief("ped", {{"a", 0.5, WalksOn()}, {"b", 0.4, Crosses()}}),
               std::invalid_argument);
  EXPECT_THROW(AgentBelief("ped", {{"a", 0.5, WalksOn()}, {"a", 0.5, Crosses()}}),
               std::invalid_argument);
  EXPECT_THROW(AgentBelief("ped", {{"a", -0.5, WalksOn()}, {"b", 1.5, Crosses()}}),
               std::invalid_argument);
  PredictionParams zero_sigma;
  zero_sigma.model_error = 0.0;
  EXPECT_THROW(Pedestrian(zero_sigma), std::invalid_argument);
  PredictionParams bad_floor;
  bad_floor.probability_floor = 0.0;
  try {
    Pedestrian(bad_floor);
    ADD_FAILURE() << "no error for probability_floor 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("probability_floor"), std::string::npos);
  }

  AgentBelief belief = Pedestrian(PredictionParams{});
  EXPECT_THROW(belief.Predict(0, 0.0, {0.1, 10}), std::runtime_error);
  belief.Update({2.0, 1.4, 1.2, 0.7});
  EXPECT_THROW(belief.Update({1.0, 0.7, 1.2, 0.7}), std::invalid_argument);
  EXPECT_THROW(belief.Update({3.0, NAN, 1.2, 0.7}), std::invalid_argument);
  EXPECT_THROW(belief.Predict(3, 2.0, {0.1, 10}), std::out_of_range);  // 2: the catch-all
  EXPECT_THROW(belief.Band(-1, 2.0, {0.1, 10}), std::out_of_range);
  EXPECT_THROW(belief.Predict(0, 2.0, {0.0, 10}), std::invalid_argument);
  EXPECT_THROW(AgentBelief("ped", {{"catch_all", 1.0, WalksOn()}}), std::invalid_argument);
}

// Bad tracker, rate, band and gate values: std::invalid_argument naming the field.
TEST(PredictionTest, RejectsBadTrackerAndGateValues) {
  struct Case {
    const char* field;
    void (*spoil)(PredictionParams*);
  };
  const Case cases[] = {
      {"tracker.acceleration_noise",
       [](PredictionParams* p) { p->tracker.acceleration_noise = -1; }},
      {"tracker.position_floor", [](PredictionParams* p) { p->tracker.position_floor = 0; }},
      {"tracker.initial_speed_sigma",
       [](PredictionParams* p) { p->tracker.initial_speed_sigma = NAN; }},
      {"rate.noise", [](PredictionParams* p) { p->rate.noise = INFINITY; }},
      {"rate.min_speed", [](PredictionParams* p) { p->rate.min_speed = -0.1; }},
      {"rate.phase_sigmas", [](PredictionParams* p) { p->rate.phase_sigmas = 0; }},
      {"band.sigmas", [](PredictionParams* p) { p->band.sigmas = 0; }},
      {"band.rate_error", [](PredictionParams* p) { p->band.rate_error = 1.0; }},
      {"band.catch_all_accel", [](PredictionParams* p) { p->band.catch_all_accel = NAN; }},
      {"gate.enter", [](PredictionParams* p) { p->gate.enter = 0; }},  // a gate of 0
      {"gate.exit", [](PredictionParams* p) { p->gate.exit = 20; }},   // above enter
      {"gate.cycles", [](PredictionParams* p) { p->gate.cycles = 0; }},
      {"gate.lateral_error", [](PredictionParams* p) { p->gate.lateral_error = -1; }},
      {"gate.speed_error", [](PredictionParams* p) { p->gate.speed_error = NAN; }},
  };
  for (const Case& c : cases) {
    PredictionParams params;
    c.spoil(&params);
    try {
      Pedestrian(params);
      ADD_FAILURE() << "no error for " << c.field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ddp::planner
